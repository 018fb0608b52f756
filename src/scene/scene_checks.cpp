#include "scene/scene_checks.hpp"

#include <algorithm>
#include <cmath>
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
  }
  checkNoOverlaps(scene, nodes);
}

}  // namespace crater
