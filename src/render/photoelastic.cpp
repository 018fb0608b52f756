#include "render/photoelastic.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace crater {
namespace {

// Where a wall contact's point lies, seen from the body's centre: -1 left, -2 right,
// -3 bottom, -4 top (see SnapshotContact).
bool wallDirection(std::int32_t wall, float& dx, float& dy) {
  switch (wall) {
    case -1: dx = -1; dy = 0; return true;
    case -2: dx = 1; dy = 0; return true;
    case -3: dx = 0; dy = -1; return true;
    case -4: dx = 0; dy = 1; return true;
    default: return false;
  }
}

}  // namespace

DiskLoads gatherDiskLoads(const Snapshot& s) {
  const std::size_t n = s.size();
  DiskLoads out;
  out.first.assign(n, 0);
  out.count.assign(n, 0);
  auto valid = [n](std::int32_t i) { return i >= 0 && static_cast<std::size_t>(i) < n; };
  for (const SnapshotContact& c : s.contacts) {
    if (!valid(c.i)) continue;
    ++out.count[c.i];
    if (valid(c.j)) ++out.count[c.j];
  }
  std::int32_t total = 0;
  for (std::size_t i = 0; i < n; ++i) {
    out.first[i] = total;
    total += out.count[i];
  }
  out.loads.resize(static_cast<std::size_t>(total));
  std::vector<std::int32_t> filled(n, 0);
  auto add = [&](std::int32_t body, float dx, float dy, float force) {
    out.loads[static_cast<std::size_t>(out.first[body] + filled[body]++)] = {dx, dy, force, 0};
  };
  for (const SnapshotContact& c : s.contacts) {
    if (!valid(c.i)) continue;
    if (valid(c.j)) {
      const double dx = s.x[c.j] - s.x[c.i], dy = s.y[c.j] - s.y[c.i];
      const double d = std::hypot(dx, dy);
      const float ux = d > 0 ? static_cast<float>(dx / d) : 1.0f;
      const float uy = d > 0 ? static_cast<float>(dy / d) : 0.0f;
      add(c.i, ux, uy, c.normal_force);
      add(c.j, -ux, -uy, c.normal_force);
    } else {
      float ux = 0, uy = 0;
      if (wallDirection(c.j, ux, uy)) {
        add(c.i, ux, uy, c.normal_force);
      } else {
        --out.count[c.i];  // an unknown wall index: drop the load, keep the layout valid
      }
    }
  }
  return out;
}

double automaticFringeValue(const Snapshot& s) {
  std::vector<float> forces;
  forces.reserve(s.contacts.size());
  for (const SnapshotContact& c : s.contacts) {
    if (c.normal_force > 0.0f) forces.push_back(c.normal_force);
  }
  double radius_sum = 0.0;
  std::size_t grains = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind[i] == BodyKind::kGrain) {
      radius_sum += s.radius[i];
      ++grains;
    }
  }
  if (forces.empty() || grains == 0) return 1.0;
  const std::size_t k = std::min(forces.size() - 1, forces.size() * 95 / 100);
  std::nth_element(forces.begin(), forces.begin() + static_cast<std::ptrdiff_t>(k), forces.end());
  const double mean_radius = radius_sum / static_cast<double>(grains);
  return 4.0 * forces[k] / (std::numbers::pi * mean_radius);
}

double fringeOrder(const ContactLoad* loads, int count, double px, double py, double radius,
                   double fringe_value) {
  // t*sigma [N/m] summed over the Flamant solutions; only the deviatoric part is needed.
  double sxx = 0.0, syy = 0.0, sxy = 0.0;
  for (int k = 0; k < count; ++k) {
    const double dx = px - loads[k].dir_x, dy = py - loads[k].dir_y;
    // Bounded at the contact point itself, where the point-load solution is singular.
    const double r = std::max(std::hypot(dx, dy), 1.0e-3);
    const double ux = dx / r, uy = dy / r;
    const double cos_theta = std::max(0.0, -(ux * loads[k].dir_x + uy * loads[k].dir_y));
    const double s = -2.0 * loads[k].force / std::numbers::pi * cos_theta / (r * radius);
    sxx += s * ux * ux;
    syy += s * uy * uy;
    sxy += s * ux * uy;
  }
  const double difference = std::sqrt((sxx - syy) * (sxx - syy) + 4.0 * sxy * sxy);
  return difference / fringe_value;
}

double photoelasticIntensity(double fringe_order) {
  const double s = std::sin(std::numbers::pi * fringe_order);
  return s * s;
}

int unresolvedFringeDisks(const Snapshot& s, double fringe_value, double pixels_per_metre) {
  const DiskLoads loads = gatherDiskLoads(s);
  int unresolved = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind[i] != BodyKind::kGrain || loads.count[i] == 0) continue;
    const double n_centre = fringeOrder(loads.loads.data() + loads.first[i], loads.count[i], 0.0,
                                        0.0, s.radius[i], fringe_value);
    if (n_centre > 0.5 * s.radius[i] * pixels_per_metre) ++unresolved;
  }
  return unresolved;
}

std::string photoelasticLabel(const Snapshot& s, double fringe_value, double pixels_per_metre) {
  char text[128];
  std::snprintf(text, sizeof text, "photoelastic I/I0 [-], f = %.3g N/m", fringe_value);
  std::string label = text;
  const int unresolved = unresolvedFringeDisks(s, fringe_value, pixels_per_metre);
  if (unresolved > 0) label += "; N unresolved in " + std::to_string(unresolved) + " disks";
  return label;
}

}  // namespace crater
