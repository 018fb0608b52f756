#include "scene/scene_checks.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <optional>
#include <string>

#include "core/errors.hpp"
#include "scene/number_text.hpp"

namespace crater {

namespace {

/// A disk with a known start position: an explicit body, or a projectile given x and y.
struct PlacedDisk {
  std::string label;  ///< its key: "bodies[2]", "projectile", "projectile[1]"
  double x, y, radius;
  const NodeRef* at;
};

/// The centre coordinate `value` of a disk of radius r must lie in [r, extent - r].
void checkInside(const std::string& coordinate_key, double value, double radius, double extent,
                 const std::string& extent_key, const NodeRef& at) {
  if (value >= radius && value <= extent - radius) return;
  at.failHere(coordinate_key + ": must be in [r, " + extent_key + " - r] = [" +
              formatApprox(radius) + ", " + formatApprox(extent - radius) + "] m to lie inside " +
              "the domain (r = " + formatApprox(radius) + " m), got " + formatNumber(value));
}

void checkDisksInside(const SceneDef& scene, const SceneNodes& nodes) {
  const DomainDef& box = scene.domain;
  for (std::size_t i = 0; i < scene.projectiles.size(); ++i) {
    const ProjectileDef& p = scene.projectiles[i];
    const DiskNodes& n = nodes.projectiles[i];
    const std::string& label = n.self.key();
    const double r = 0.5 * p.diameter;
    if (p.diameter > box.width || p.diameter > box.height) {
      n.self.failHere(label + ".diameter: must fit in the domain (" + formatNumber(box.width) +
                      " x " + formatNumber(box.height) + " m), got " + formatNumber(p.diameter));
    }
    if (p.x) checkInside(label + ".x", *p.x, r, box.width, "domain.width", n.x.value_or(n.self));
    if (p.y) checkInside(label + ".y", *p.y, r, box.height, "domain.height", n.y.value_or(n.self));
  }
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    const BodyDef& b = scene.bodies[i];
    const DiskNodes& n = nodes.bodies[i];
    const std::string& label = n.self.key();
    checkInside(label + ".x", b.x, b.radius, box.width, "domain.width", n.x.value_or(n.self));
    checkInside(label + ".y", b.y, b.radius, box.height, "domain.height", n.y.value_or(n.self));
  }
}

/// The least mean squared diameter E[d^2] [m^2] the bed's grains can have (exact for mono,
/// uniform in d and discrete number fractions; min^2 for the truncated normal).
double leastMeanSquareDiameter(const SizeDistributionDef& size) {
  if (size.kind == SizeKind::kMono) return size.diameter * size.diameter;
  if (size.kind == SizeKind::kUniform) {
    return (size.min * size.min + size.min * size.max + size.max * size.max) / 3.0;
  }
  if (size.kind == SizeKind::kDiscrete) {
    double sum = 0.0;
    for (std::size_t k = 0; k < size.diameters.size(); ++k) {
      sum += size.fractions[k] * size.diameters[k] * size.diameters[k];
    }
    return sum;
  }
  return size.min * size.min;
}

/// The least depth [m] a bed of `count` grains can have in a box `width` wide: its grains'
/// area count * pi/4 * E[d^2] at the densest packing of disks, phi = pi / (2 sqrt 3) = 0.9069,
/// spread over the width. 0 without a bed, and for a given bed (bed.file), whose grains are
/// only known once its file is read: the floor is then the bound.
double leastBedDepth(const SceneDef& scene) {
  if (!scene.bed.present || !scene.bed.file.empty()) return 0.0;
  const double phi = std::numbers::pi / (2.0 * std::sqrt(3.0));
  return static_cast<double>(scene.bed.count) * 0.25 * std::numbers::pi *
         leastMeanSquareDiameter(scene.bed.size) / (phi * scene.domain.width);
}

/// A projectile without y is placed `gap` above the bed's surface (or the floor, y = 0), so
/// its top is at least at least_bed_depth + gap + diameter, which must lie inside the box.
void checkDroppedProjectilesFit(const SceneDef& scene, const SceneNodes& nodes) {
  const double height = scene.domain.height;
  const double bed = leastBedDepth(scene);
  for (std::size_t i = 0; i < scene.projectiles.size(); ++i) {
    const ProjectileDef& p = scene.projectiles[i];
    if (p.y || bed + p.gap + p.diameter <= height) continue;
    const NodeRef& at = nodes.projectiles[i].self;
    const std::string below =
        bed > 0.0 ? "the bed's surface, which lies at least " + formatApprox(bed) + " m up (" +
                        std::to_string(scene.bed.count) + " grains at the densest packing, 0.907)"
                  : "the bed's surface (or the floor)";
    at.failHere(at.key() + ": without y it is placed gap = " + formatNumber(p.gap) + " m above " +
                below + ", so its top is at least at " + formatApprox(bed + p.gap + p.diameter) +
                " m, above domain.height = " + formatNumber(height) + " m; lower " + at.key() +
                ".gap" + (bed > 0.0 ? " or bed.count, raise domain.height," : "") + " or give " +
                at.key() + ".y");
  }
}

/// The largest diameter the distribution can draw [m] (discrete: of the entries drawn).
double largestDiameter(const SizeDistributionDef& size) {
  if (size.kind == SizeKind::kMono) return size.diameter;
  if (size.kind != SizeKind::kDiscrete) return size.max;
  double largest = 0.0;
  for (std::size_t k = 0; k < size.diameters.size() && k < size.fractions.size(); ++k) {
    if (size.fractions[k] > 0.0) largest = std::max(largest, size.diameters[k]);
  }
  return largest;
}

/// Every grain is deposited inside the box: the largest must fit in its width and height.
void checkGrainsFit(const SceneDef& scene, const SceneNodes& nodes) {
  if (!scene.bed.present || !nodes.bed) return;
  const double largest = largestDiameter(scene.bed.size);
  const double room = std::min(scene.domain.width, scene.domain.height);
  if (largest <= room) return;
  nodes.bed->failHere("bed.size: its largest grain (" + formatNumber(largest) +
                      " m across) does not fit in the domain (" + formatNumber(scene.domain.width) +
                      " x " + formatNumber(scene.domain.height) +
                      " m); make the grains smaller or the domain larger");
}

/// The grains cover count * pi/4 * E[d^2]; no packing of disks is denser than the hexagonal
/// one, phi = pi / (2 sqrt 3) = 0.9069, so a bed needing more than phi * width * height
/// cannot fit in the box (the run would fail at its first step with a huge overlap).
void checkBedFits(const SceneDef& scene, const SceneNodes& nodes) {
  if (!scene.bed.present || !nodes.bed || !scene.bed.file.empty()) return;
  const double kHexagonalPacking = std::numbers::pi / (2.0 * std::sqrt(3.0));
  const double grain_area = static_cast<double>(scene.bed.count) * 0.25 * std::numbers::pi *
                            leastMeanSquareDiameter(scene.bed.size);
  const double box_area = scene.domain.width * scene.domain.height;
  if (grain_area <= kHexagonalPacking * box_area) return;
  nodes.bed->failHere("bed: " + std::to_string(scene.bed.count) + " grains cover " +
                      formatApprox(grain_area) + " m^2, more than the domain (" +
                      formatNumber(scene.domain.width) + " x " +
                      formatNumber(scene.domain.height) + " m) can hold even at the densest "
                      "packing (0.907 of " + formatApprox(box_area) +
                      " m^2); lower bed.count or enlarge the domain");
}

/// Disks that overlap at the start get a huge repulsion in the first step; say which two.
void checkNoOverlaps(const SceneDef& scene, const SceneNodes& nodes) {
  std::vector<PlacedDisk> disks;
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    const BodyDef& b = scene.bodies[i];
    disks.push_back({nodes.bodies[i].self.key(), b.x, b.y, b.radius, &nodes.bodies[i].self});
  }
  for (std::size_t i = 0; i < scene.projectiles.size(); ++i) {
    const ProjectileDef& p = scene.projectiles[i];
    if (p.x && p.y) {
      disks.push_back({nodes.projectiles[i].self.key(), *p.x, *p.y, 0.5 * p.diameter,
                       &nodes.projectiles[i].self});
    }
  }
  // Sweep along x: only disks whose x-extents meet can overlap, so the check stays
  // O(n log n) for the thousands of bodies a hand-built packing may hold.
  std::vector<std::size_t> order(disks.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return disks[a].x - disks[a].radius < disks[b].x - disks[b].radius;
  });
  // Report the pair whose later member comes first in the file, so the message is stable.
  std::optional<std::pair<std::size_t, std::size_t>> worst;
  for (std::size_t oi = 0; oi < order.size(); ++oi) {
    const PlacedDisk& a = disks[order[oi]];
    for (std::size_t oj = oi + 1; oj < order.size(); ++oj) {
      const PlacedDisk& b = disks[order[oj]];
      if (b.x - b.radius > a.x + a.radius) break;
      const double distance = std::hypot(b.x - a.x, b.y - a.y);
      const double sum = a.radius + b.radius;
      // Touching disks are fine; allow for rounding in hand-written positions.
      if (sum - distance <= 1.0e-9 * sum) continue;
      const auto pair = std::minmax(order[oi], order[oj]);
      const std::pair<std::size_t, std::size_t> key{pair.second, pair.first};
      if (!worst || key < *worst) worst = key;
    }
  }
  if (!worst) return;
  const PlacedDisk& later = disks[worst->first];
  const PlacedDisk& earlier = disks[worst->second];
  const double distance = std::hypot(later.x - earlier.x, later.y - earlier.y);
  const double sum = later.radius + earlier.radius;
  later.at->failHere(later.label + ": overlaps " + earlier.label + " by " +
                     formatApprox(sum - distance) + " m (centres " + formatApprox(distance) +
                     " m apart, radii sum " + formatApprox(sum) +
                     " m); disks placed by hand must not overlap at the start");
}

}  // namespace

void checkScene(const SceneDef& scene, const SceneNodes& nodes) {
  const std::string add_domain = "add domain: {width: .., height: ..} [m]";
  if (!scene.domain.present) {
    if (nodes.walls) {
      nodes.walls->failHere("walls: need a domain (walls are the sides of the box); " + add_domain +
                            ", or remove walls");
    }
    if (nodes.bed) {
      nodes.bed->failHere("bed: needs a domain to be deposited in; " + add_domain +
                          ", or remove bed");
    }
  } else {
    checkDisksInside(scene, nodes);
    checkGrainsFit(scene, nodes);
    checkBedFits(scene, nodes);
    checkDroppedProjectilesFit(scene, nodes);
  }
  checkNoOverlaps(scene, nodes);
  if (scene.contact.damping == DampingKind::kLammps && !scene.contact.gamma_n && nodes.bed &&
      !scene.bed.file.empty()) {
    nodes.bed->failHere("contact.damping: lammps takes gamma_n from contact.restitution for a pair of the "
                        "lightest bodies, which a given bed's file decides: give contact.gamma_n [1/s] "
                        "with bed.file");
  }
  if (scene.contact.damping == DampingKind::kLammps && scene.walls.restitution && nodes.walls &&
      !scene.bed.file.empty()) {
    nodes.walls->failHere("walls.restitution with contact.damping: lammps sets the walls' gamma_n for the "
                          "lightest body, which a given bed's file decides: remove it (the walls then take "
                          "contact.gamma_n)");
  }
}

}  // namespace crater
