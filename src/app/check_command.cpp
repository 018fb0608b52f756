// crater check SCENE.yaml [--set KEY=VALUE]...: validates a scene and prints what it
// implies, before any time is spent on it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "app/command_line.hpp"
#include "app/commands.hpp"
#include "bed/given_bed.hpp"
#include "core/errors.hpp"
#include "core/restitution_model.hpp"
#include "run/world_setup.hpp"
#include "scene/scene_reader.hpp"

namespace crater {
namespace {

// The smallest grain a size distribution can produce [m].
double smallestDiameter(const SizeDistributionDef& s) {
  if (s.kind == "mono") return s.diameter;
  if (s.kind == "discrete") return *std::min_element(s.diameters.begin(), s.diameters.end());
  return s.min;
}

// A throughput for the run-time estimate, measured on a 2-core 2026 machine for a 16k
// bed (the figure in bench/RESULTS.md will replace it).
constexpr double kNominalParticleStepsPerSecond = 2.0e7;

}  // namespace

int checkCommand(int argc, char** argv) {
  const CommandLine line = parseCommandLine(argc, argv, 2, {}, {"--help"});
  if (line.has("--help")) {
    std::puts("crater check SCENE.yaml [--set KEY=VALUE]...\n\nValidates the scene (exit 2 with the "
              "reason if it is bad) and prints the derived quantities: masses, contact time,\n"
              "time step and its stability limit, restitution and damping, estimated steps and run time.");
    return 0;
  }
  if (line.positional.size() != 1) throw InputError("crater check takes one scene file");
  const SceneDef scene = readScene(line.positional[0], line.sets);
  const WorldConfig config = worldConfigFor(scene);
  // The lightest and heaviest bodies set the contact times; place them far apart.
  World world(config);
  double far = 0.0;
  std::int64_t bodies = 0;
  std::vector<std::string> labels;  // what each representative body stands for
  if (scene.bed.present) {
    double d = smallestDiameter(scene.bed.size);
    std::int64_t count = scene.bed.count;
    if (!scene.bed.file.empty()) {
      // A given bed is read and checked (bad rows exit 2 here too), not relaxed.
      BedDef given = scene.bed;
      given.relax = 0.0;
      const PreparedBed bed = loadGivenBed(given, config, scene.domain.width, scene.domain.height);
      count = static_cast<std::int64_t>(bed.grains.size());
      d = 2.0 * std::min_element(bed.grains.begin(), bed.grains.end(), [](const BedGrain& a, const BedGrain& b) {
            return a.radius < b.radius;
          })->radius;
    }
    world.add({.x = far += 1.0, .radius = 0.5 * d, .density = scene.bed.density});
    world.add({.x = far += 1.0, .radius = 0.5 * d, .density = scene.bed.density});
    labels = {"lightest grain", ""};
    bodies += count;
  }
  for (const BodyDef& b : scene.bodies) {
    BodySpec s = bodySpecFor(b);
    s.x = far += 1.0;
    world.add(s);
    labels.push_back("body");
    ++bodies;
  }
  for (const ProjectileDef& p : scene.projectiles) {
    world.add({.x = far += 1.0, .radius = 0.5 * p.diameter, .density = p.density});
    labels.push_back("projectile");
    ++bodies;
  }
  const StepChoice step = world.timeStep();
  std::printf("scene %s (%s): valid\n", scene.name.c_str(), scene.source_path.c_str());
  std::printf("  bodies: %lld\n", static_cast<long long>(bodies));
  const Particles& p = world.particles();
  for (std::uint32_t id = 0; id < p.size(); ++id) {
    if (labels[id].empty()) continue;
    const std::uint32_t k = world.indexOf(id);
    std::printf("  %-14s r = %.4g m, m = %.4g kg, I = %.4g kg m^2\n", labels[id].c_str(),
                p.radius[k], p.mass[k], 0.5 * p.mass[k] * p.radius[k] * p.radius[k]);
  }
  const ContactDef& c = scene.contact;
  std::printf("  restitution e = %.4g -> damping ratio %.5g (clipped model; the textbook "
              "formula would give %.5g and a measured e of %.4g)\n",
              c.restitution, config.body_law.zeta,
              c.restitution < 1 ? unclippedDampingRatio(c.restitution) : 0.0,
              clippedCollision(c.restitution < 1 ? unclippedDampingRatio(c.restitution) : 0.0).restitution);
  std::printf("  contact time t_c = %.5g s (shortest pair, clipped model)\n", step.contact_time);
  std::printf("  time step dt = %.5g s (%s), stability limit %.5g s (%s)\n", step.dt,
              scene.time.dt ? "given" : "dt_fraction * t_c", step.limit, step.limiting_pair.c_str());
  if (step.dt > step.limit) {
    throw InputError("time.dt = " + std::to_string(step.dt) + " s is above the stability limit " +
                     std::to_string(step.limit) + " s");
  }
  const double steps = std::ceil(scene.time.end / step.dt);
  std::printf("  end time %.4g s: %.4g steps; at %.1e particle-steps/s, about %.3g s of run time\n",
              scene.time.end, steps, kNominalParticleStepsPerSecond,
              steps * static_cast<double>(bodies) / kNominalParticleStepsPerSecond);
  return 0;
}

}  // namespace crater
