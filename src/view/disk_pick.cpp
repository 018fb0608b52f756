#include "view/disk_pick.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace crater {

std::optional<DiskInfo> pickDisk(const Snapshot& s, double x, double y) {
  std::size_t best = s.size();
  double best_d2 = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double dx = x - s.x[i], dy = y - s.y[i];
    const double d2 = dx * dx + dy * dy;
    const double r = s.radius[i];
    if (d2 <= r * r && d2 < best_d2) {
      best = i;
      best_d2 = d2;
    }
  }
  if (best == s.size()) return std::nullopt;
  return diskInfo(s, best);
}

std::optional<DiskInfo> findDisk(const Snapshot& s, std::uint32_t id) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.id[i] == id) return diskInfo(s, i);
  }
  return std::nullopt;
}

DiskInfo diskInfo(const Snapshot& s, std::size_t best) {
  DiskInfo info;
  info.index = best;
  info.id = s.id[best];
  info.kind = s.kind[best] == BodyKind::kGrain        ? "grain"
              : s.kind[best] == BodyKind::kProjectile ? "projectile"
                                                      : "body";
  info.x = s.x[best];
  info.y = s.y[best];
  info.radius = s.radius[best];
  info.vx = s.vx[best];
  info.vy = s.vy[best];
  info.omega = s.omega[best];
  info.force = s.contact_force[best];
  const auto me = static_cast<std::int32_t>(best);
  for (const SnapshotContact& c : s.contacts) {
    if (c.i == me || c.j == me) {
      ++info.contacts;
      info.max_contact_force = std::max(info.max_contact_force, double{c.normal_force});
    }
  }
  return info;
}

}  // namespace crater
