#include "run/scene_check.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "bed/bed_levelling.hpp"
#include "bed/bed_preparation.hpp"
#include "bed/given_bed.hpp"
#include "core/hertz_model.hpp"
#include "core/restitution_model.hpp"
#include "core/world.hpp"
#include "run/bed_structure_report.hpp"
#include "run/material_laws.hpp"
#include "run/world_setup.hpp"

namespace crater {
namespace {

// The smallest grain a size distribution can produce [m].
double smallestDiameter(const SizeDistributionDef& s) {
  if (s.kind == SizeKind::kMono) return s.diameter;
  if (s.kind == SizeKind::kDiscrete) return *std::min_element(s.diameters.begin(), s.diameters.end());
  return s.min;
}

/// One group and a body that stands for it.
struct BodyGroup {
  std::string label;
  std::string material;
  BodySpec spec;  ///< its position is not used
  std::int64_t count = 0;
};

void addToGroup(std::vector<BodyGroup>& groups, const std::string& label, const std::string& material,
                BodySpec spec, const SceneDef& scene) {
  spec.material = materialIndexOf(scene, material);
  for (BodyGroup& g : groups) {
    if (g.label == label && g.material == material && g.spec.radius == spec.radius &&
        g.spec.density == spec.density && g.spec.fixed == spec.fixed && g.spec.rotation == spec.rotation) {
      ++g.count;
      return;
    }
  }
  groups.push_back({label, material, spec, 1});
}

/// Every pair of the materials the bodies use, each once.
std::vector<CheckedMaterialPair> materialPairs(const SceneDef& scene) {
  std::vector<CheckedMaterialPair> out;
  const std::vector<MaterialValues> used = usedMaterials(scene);
  const bool hertz = scene.contact.model == ContactModelKind::kHertz;
  const bool lammps = scene.contact.damping == DampingKind::kLammps;
  for (std::size_t a = 0; a < used.size(); ++a) {
    for (std::size_t b = a; b < used.size(); ++b) {
      const PairValues v = pairValues(scene, used[a], used[b]);
      const double damping = lammps  ? 0.0
                             : hertz ? hertzDampingForRestitution(v.restitution)
                                     : dampingRatioForRestitution(v.restitution);
      out.push_back({v.a, v.b, v.restitution, v.friction, v.from_entry_restitution, v.from_entry_friction, damping,
                     hertz ? v.effective_modulus : 0.0});
    }
  }
  return out;
}

// The throughput the run-time estimate assumes [particle-steps/s]: a cautious figure for
// one core on a 16k bed (bench/RESULTS.md has measured ones, which are higher).
constexpr double kNominalParticleStepsPerSecond = 2.0e7;

}  // namespace

SceneCheck checkSceneFigures(const SceneDef& scene) {
  SceneCheck check;
  check.name = scene.name;
  check.source_path = scene.source_path;
  const WorldConfig config = worldConfigFor(scene);
  std::vector<BodyGroup> groups;
  if (scene.bed.present) {
    double d = smallestDiameter(scene.bed.size);
    std::int64_t count = scene.bed.count;
    if (!scene.bed.file.empty()) {
      // A given bed is read and checked (bad rows are InputError here too), not relaxed.
      BedDef given = scene.bed;
      given.relax = 0.0;
      const PreparedBed bed = loadGivenBed(given, bedConfigFor(scene, config), scene.domain.width, scene.domain.height);
      count = static_cast<std::int64_t>(bed.grains.size());
      const auto [small, large] = std::minmax_element(
          bed.grains.begin(), bed.grains.end(),
          [](const BedGrain& a, const BedGrain& b) { return a.radius < b.radius; });
      d = 2.0 * small->radius;
      check.given_bed = CheckedGivenBed{scene.bed.file, count, small->radius, large->radius};
    }
    groups.push_back({"lightest grain", scene.bed.material,
                      {.radius = 0.5 * d, .density = scene.bed.density,
                       .material = materialIndexOf(scene, scene.bed.material)},
                      count});
  }
  for (const BodyDef& b : scene.bodies) addToGroup(groups, "body", b.material, bodySpecFor(b), scene);
  for (const ProjectileDef& p : scene.projectiles) {
    addToGroup(groups, "projectile", p.material, {.radius = 0.5 * p.diameter, .density = p.density}, scene);
  }
  // The lightest and heaviest bodies set the contact times: two of each group (where it has
  // two, so that their pair counts too), far apart.
  World world(config);
  double far = 0.0;
  for (const BodyGroup& group : groups) {
    check.bodies += group.count;
    for (std::int64_t k = 0; k < std::min<std::int64_t>(group.count, 2); ++k) {
      BodySpec s = group.spec;
      s.x = far += 1.0;
      s.y = 0.0;
      world.add(s);
    }
  }
  check.step = world.timeStep();
  const double thickness = config.thickness;
  for (const BodyGroup& group : groups) {
    Particles one;
    one.add(group.spec, thickness);
    const double m = one.mass[0], r = one.radius[0];
    check.groups.push_back({group.label, group.count, r, m, 0.5 * m * r * r, group.material});
  }
  check.material_pairs = materialPairs(scene);
  const ContactDef& c = scene.contact;
  check.restitution = c.restitution;
  check.damping_ratio = config.body_law.zeta;
  check.textbook_damping_ratio = c.restitution < 1 ? unclippedDampingRatio(c.restitution) : 0.0;
  check.textbook_restitution = clippedCollision(check.textbook_damping_ratio).restitution;
  check.lammps_damping = config.body_law.lammps;
  check.gamma_n = config.body_law.gamma_n;
  check.wall_gamma_n = config.wall_law.gamma_n;
  check.gamma_t = config.body_law.gamma_t;
  check.dt_given = scene.time.dt.has_value();
  check.end_time = scene.time.end;
  check.steps = std::ceil(scene.time.end / check.step.dt);
  check.nominal_rate = kNominalParticleStepsPerSecond;
  check.run_time_estimate = check.steps * static_cast<double>(check.bodies) / kNominalParticleStepsPerSecond;
  return check;
}

std::optional<CheckedBedStructure> checkBedStructure(const SceneDef& scene, bool prepare) {
  if (!scene.bed.present) return std::nullopt;
  const WorldConfig config = bedConfigFor(scene, worldConfigFor(scene));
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
  if (!bed) return std::nullopt;
  const double impact_x = scene.projectiles.empty() ? 0.5 * scene.domain.width
                                                    : scene.projectiles.front().x.value_or(0.5 * scene.domain.width);
  return CheckedBedStructure{structureOfBed(*bed, scene, impact_x), bed->surface_height,
                             lowestColumnTop(bed->grains, scene.domain.width), bed->from_cache, given};
}

}  // namespace crater
