#include "run/bed_structure_report.hpp"

#include <cmath>

namespace crater {
namespace {

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

double roughnessHalfWidth(const SceneDef& scene, double mean_grain_diameter) {
  if (!scene.projectiles.empty()) return 1.5 * scene.projectiles.front().diameter;
  return 10.0 * mean_grain_diameter;
}

BedStructure structureOfBed(const PreparedBed& bed, const SceneDef& scene, double impact_x) {
  DiskSet disks;
  double mean_d = 0.0;
  for (const BedGrain& g : bed.grains) {
    disks.add(g.x, g.y, g.radius);
    mean_d += 2.0 * g.radius;
  }
  mean_d /= static_cast<double>(std::max<std::size_t>(1, bed.grains.size()));
  const BedSite site{.walls = {.width = scene.domain.width, .left = scene.walls.left,
                               .right = scene.walls.right, .bottom = scene.walls.bottom},
                     .surface_y = bed.surface_height,
                     .impact_x = impact_x,
                     .roughness_half_width = roughnessHalfWidth(scene, mean_d)};
  return measureBedStructure(disks, site);
}

nlohmann::json bedStructureJson(const BedStructure& s) {
  return {{"packing_fraction", number(s.packing_fraction)},
          {"coordination", number(s.coordination)},
          {"rattler_fraction", number(s.rattler_fraction)},
          {"psi6", number(s.psi6)},
          {"crystalline_fraction", number(s.crystalline_fraction)},
          {"surface_roughness", number(s.surface_roughness)},
          {"neighbour_rule", s.neighbour_rule},
          {"bulk_grains", s.bulk_grains},
          {"bulk_window", {s.bulk.x0, s.bulk.x1, s.bulk.y0, s.bulk.y1}}};
}

}  // namespace crater
