// crater check SCENE.yaml [--set KEY=VALUE]...: validates a scene and prints what it
// implies, before any time is spent on it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "app/command_line.hpp"
#include "app/commands.hpp"
#include "bed/bed_preparation.hpp"
#include "bed/given_bed.hpp"
#include "core/errors.hpp"
#include "core/restitution_model.hpp"
#include "run/bed_structure_report.hpp"
#include "run/world_setup.hpp"
#include "scene/scene_reader.hpp"

namespace crater {
namespace {

// The smallest grain a size distribution can produce [m].
double smallestDiameter(const SizeDistributionDef& s) {
  if (s.kind == SizeKind::kMono) return s.diameter;
  if (s.kind == SizeKind::kDiscrete) return *std::min_element(s.diameters.begin(), s.diameters.end());
  return s.min;
}

/// Bodies alike in kind, radius, density and motion, printed as one line.
struct BodyGroup {
  std::string label;  ///< "lightest grain", "body", "projectile"
  BodySpec spec;      ///< one of them (its position is not used)
  std::int64_t count = 0;
};

void addToGroup(std::vector<BodyGroup>& groups, const std::string& label, const BodySpec& spec) {
  for (BodyGroup& g : groups) {
    if (g.label == label && g.spec.radius == spec.radius && g.spec.density == spec.density &&
        g.spec.fixed == spec.fixed && g.spec.rotation == spec.rotation) {
      ++g.count;
      return;
    }
  }
  groups.push_back({label, spec, 1});
}

// The throughput the run-time estimate assumes [particle-steps/s]: a cautious figure for
// one core on a 16k bed (bench/RESULTS.md has measured ones, which are higher).
constexpr double kNominalParticleStepsPerSecond = 2.0e7;

// The bed's structure: a deposited bed's where it is in the cache or `prepare` asks for it;
// a given bed's from its file (never from the cache, whose beds are deposited ones), where
// it needs no relaxation or `prepare` asks for it.
void printBedStructure(const SceneDef& scene, const WorldConfig& config, bool prepare) {
  std::optional<PreparedBed> bed;
  const bool given = !scene.bed.file.empty();
  if (given) {
    if (scene.bed.relax == 0.0 || prepare) {
      bed = loadGivenBed(scene.bed, config, scene.domain.width, scene.domain.height);
    }
  } else {
    const std::filesystem::path cache = defaultBedCacheDir();
    bed = cachedBed(scene.bed, config, scene.domain.width, cache);
    if (!bed && prepare) bed = prepareBed(scene.bed, config, scene.domain.width, cache);
  }
  if (!bed) {
    std::puts(given ? "  bed structure: the given bed is not relaxed yet (crater check --bed relaxes it)"
                    : "  bed structure: the bed is not prepared yet (crater check --bed prepares it)");
    return;
  }
  const double impact_x = scene.projectiles.empty() ? 0.5 * scene.domain.width
                                                    : scene.projectiles.front().x.value_or(0.5 * scene.domain.width);
  const BedStructure s = structureOfBed(*bed, scene, impact_x);
  std::printf("  bed structure (%s bed; bulk %lld grains, %.0f mean diameters from walls, floor and surface):\n",
              given ? "given" : bed->from_cache ? "cached" : "prepared", static_cast<long long>(s.bulk_grains), kBulkMargin);
  std::printf("    packing fraction %.4f, coordination Z = %.3f (rattlers %.1f %% excluded)\n",
              s.packing_fraction, s.coordination, 100.0 * s.rattler_fraction);
  std::printf("    |psi6| = %.3f, crystalline fraction %.1f %% (%s), surface roughness %.3g mm\n", s.psi6,
              100.0 * s.crystalline_fraction, s.neighbour_rule.c_str(), 1e3 * s.surface_roughness);
}

}  // namespace

int checkCommand(int argc, char** argv) {
  const CommandLine line = parseCommandLine(argc, argv, 2, {}, {"--help", "--bed"});
  if (line.has("--help")) {
    std::puts("crater check SCENE.yaml [--set KEY=VALUE]... [--bed]\n\nValidates the scene (exit 2 with the "
              "reason if it is bad) and prints the derived quantities: masses, contact time,\n"
              "time step and its stability limit, restitution and damping, estimated steps and run time,\n"
              "and the bed's structure (packing fraction, coordination, rattlers, psi6, crystalline\n"
              "fraction, surface roughness) when the prepared bed is in the cache.\n"
              "  --bed   prepare the bed (or take it from the cache) to print its structure");
    return 0;
  }
  if (line.positional.size() != 1) throw InputError("crater check takes one scene file");
  const SceneDef scene = readScene(line.positional[0], line.sets);
  const WorldConfig config = worldConfigFor(scene);
  // The lightest and heaviest bodies set the contact times; place them far apart. Bodies
  // alike in kind, size, density and motion are one group, printed as one line with its
  // count, so that a scene of thousands of bodies prints a few lines.
  World world(config);
  double far = 0.0;
  std::vector<BodyGroup> groups;
  std::string bed_line;
  if (scene.bed.present) {
    double d = smallestDiameter(scene.bed.size);
    std::int64_t count = scene.bed.count;
    if (!scene.bed.file.empty()) {
      // A given bed is read and checked (bad rows exit 2 here too), not relaxed.
      BedDef given = scene.bed;
      given.relax = 0.0;
      const PreparedBed bed = loadGivenBed(given, config, scene.domain.width, scene.domain.height);
      count = static_cast<std::int64_t>(bed.grains.size());
      const auto [small, large] = std::minmax_element(
          bed.grains.begin(), bed.grains.end(),
          [](const BedGrain& a, const BedGrain& b) { return a.radius < b.radius; });
      d = 2.0 * small->radius;
      char text[160];
      std::snprintf(text, sizeof text, "  bed: %lld grains from %s, r = %.4g to %.4g m",
                    static_cast<long long>(count), scene.bed.file.c_str(), small->radius,
                    large->radius);
      bed_line = text;
    }
    groups.push_back({"lightest grain", {.radius = 0.5 * d, .density = scene.bed.density}, count});
  }
  for (const BodyDef& b : scene.bodies) addToGroup(groups, "body", bodySpecFor(b));
  for (const ProjectileDef& p : scene.projectiles) {
    addToGroup(groups, "projectile", {.radius = 0.5 * p.diameter, .density = p.density});
  }
  std::int64_t bodies = 0;
  std::vector<std::size_t> group_of;  // the group each representative body stands for
  for (std::size_t g = 0; g < groups.size(); ++g) {
    bodies += groups[g].count;
    // Two of a group, where it has two, so that their pair's contact time counts too.
    for (std::int64_t k = 0; k < std::min<std::int64_t>(groups[g].count, 2); ++k) {
      BodySpec s = groups[g].spec;
      s.x = far += 1.0;
      s.y = 0.0;
      world.add(s);
      group_of.push_back(g);
    }
  }
  const StepChoice step = world.timeStep();
  std::printf("scene %s (%s): valid\n", scene.name.c_str(), scene.source_path.c_str());
  std::printf("  bodies: %lld\n", static_cast<long long>(bodies));
  if (!bed_line.empty()) std::puts(bed_line.c_str());
  const Particles& p = world.particles();
  for (std::uint32_t id = 0; id < p.size(); ++id) {
    if (id > 0 && group_of[id] == group_of[id - 1]) continue;
    const BodyGroup& group = groups[group_of[id]];
    const std::uint32_t k = world.indexOf(id);
    const std::string label = group.label == "lightest grain" || group.count == 1
                                  ? group.label
                                  : std::to_string(group.count) + " x " + group.label;
    std::printf("  %-14s r = %.4g m, m = %.4g kg, I = %.4g kg m^2\n", label.c_str(),
                p.radius[k], p.mass[k], 0.5 * p.mass[k] * p.radius[k] * p.radius[k]);
  }
  const ContactDef& c = scene.contact;
  if (config.body_law.lammps) {
    std::printf("  damping: lammps, gamma_n = %.6g 1/s (walls %.6g 1/s), gamma_t = %.6g 1/s, F_n "
                "unclipped, no onset correction\n",
                config.body_law.gamma_n, config.wall_law.gamma_n, config.body_law.gamma_t);
  } else {
    std::printf("  restitution e = %.4g -> damping ratio %.5g (clipped model; the textbook "
                "formula would give %.5g and a measured e of %.4g)\n",
                c.restitution, config.body_law.zeta,
                c.restitution < 1 ? unclippedDampingRatio(c.restitution) : 0.0,
                clippedCollision(c.restitution < 1 ? unclippedDampingRatio(c.restitution) : 0.0).restitution);
  }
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
  if (scene.bed.present) printBedStructure(scene, config, line.has("--bed"));
  return 0;
}

}  // namespace crater
