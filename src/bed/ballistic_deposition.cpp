#include "bed/ballistic_deposition.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <string>

#include "bed/disk_grid.hpp"
#include "core/errors.hpp"

namespace crater {

namespace {

/// A disk needs a handful of rolls and falls; thousands mean a loop, not a pile.
constexpr int kMaxMovesPerDisk = 10000;
/// A hit this far behind the current roll angle [rad] is taken as a contact now: it is a
/// disk touched at the start of the roll, and rounding put its entry just behind.
constexpr double kAngleTolerance = 1.0e-11;
/// A landing point this far above the falling disk's centre, relative to the contact
/// distance r_i + r_j, is a disk touched now rather than one beside or above it.
constexpr double kLandingTolerance = 1.0e-12;
/// Below this, two contact normals count as parallel (no wedge can form) [-].
constexpr double kParallelNormals = 1.0e-14;

enum class SupportKind { kNone, kFloor, kWall, kDisk };

/// A contact of the moving disk, with the unit normal from the support to its centre.
struct Support {
  SupportKind kind = SupportKind::kNone;
  std::int32_t id = -1;  ///< disk index when kind is kDisk
  double nx = 0.0, ny = 0.0;
};

enum class Motion { kRest, kPivotOld, kPivotNew, kFall };

/// Which contacts a frictionless disk under gravity g = (0, -1) keeps when it touches a
/// (the support it rolled on) and b (the one it just met). This is the two-contact linear
/// complementarity problem: forces f >= 0 along the normals, accelerations that do not
/// close a contact, and no force on a contact that opens. Its matrix (the Gram matrix of
/// the normals) is positive definite, so exactly one case holds:
///  - rest:    f_a n_a + f_b n_b = (0, 1), f_a, f_b >= 0 (gravity in the normals' cone);
///  - pivot k: f_k = n_k.y > 0 and the rolling acceleration t = g + n_k.y n_k leaves the
///             other contact open, t . n_other >= 0;
///  - fall:    both normals point down or sideways.
Motion resolveTwoContacts(const Support& a, const Support& b) {
  const double det = a.nx * b.ny - a.ny * b.nx;
  if (std::abs(det) > kParallelNormals && -b.nx / det >= 0.0 && a.nx / det >= 0.0) {
    return Motion::kRest;
  }
  auto keeps = [](const Support& pivot, const Support& other) {
    if (pivot.kind != SupportKind::kDisk || !(pivot.ny > 0.0)) return false;
    const double tx = pivot.ny * pivot.nx, ty = -1.0 + pivot.ny * pivot.ny;
    return tx * other.nx + ty * other.ny >= 0.0;
  };
  if (keeps(b, a)) return Motion::kPivotNew;
  if (keeps(a, b)) return Motion::kPivotOld;
  if (a.ny <= 0.0 && b.ny <= 0.0) return Motion::kFall;
  return Motion::kRest;  // a marginal wedge that rounding put just outside every case
}

class Depositor {
 public:
  Depositor(const std::vector<double>& radii, double width)
      : radii_(radii), width_(width), grid_(width, minRadius(radii), maxRadius(radii)) {
    placed_.reserve(radii.size());
  }

  void place(double x) {
    const std::size_t i = placed_.size();
    const double r = radii_[i];
    double y = std::numeric_limits<double>::infinity();
    Support support = fall(x, y, r, -1);
    std::int32_t exclude = -1;  // a contact the current roll is known to leave
    for (int move = 0; support.kind == SupportKind::kDisk; ++move) {
      if (move >= kMaxMovesPerDisk) {
        throw NumericalFailure("ballistic deposition: disk " + std::to_string(i) +
                               " (radius " + std::to_string(r) + " m) found no rest after " +
                               std::to_string(kMaxMovesPerDisk) + " rolls and falls near x = " +
                               std::to_string(x) + " m, y = " + std::to_string(y) + " m");
      }
      const Support hit = roll(support.id, x, y, r, exclude);
      if (hit.kind == SupportKind::kNone) {  // reached the height of the support's centre
        support = fall(x, y, r, support.id);
        exclude = -1;
        continue;
      }
      if (hit.kind == SupportKind::kFloor) break;
      const Support old = diskContact(support.id, x, y);
      const Support met = hit.kind == SupportKind::kDisk ? diskContact(hit.id, x, y) : hit;
      const Motion motion = resolveTwoContacts(old, met);
      if (motion == Motion::kRest) break;
      if (motion == Motion::kPivotNew) {
        exclude = support.id;
        support = met;
      } else if (motion == Motion::kPivotOld) {
        exclude = met.id;
      } else {
        support = fall(x, y, r, support.id);
        exclude = -1;
      }
    }
    placed_.push_back({x, y, r});
    grid_.insert(static_cast<std::int32_t>(i), x, y, r);
  }

  std::vector<PlacedDisk> take() { return std::move(placed_); }

 private:
  static double minRadius(const std::vector<double>& radii) {
    return radii.empty() ? 1.0 : *std::min_element(radii.begin(), radii.end());
  }
  static double maxRadius(const std::vector<double>& radii) {
    return radii.empty() ? 1.0 : *std::max_element(radii.begin(), radii.end());
  }

  Support diskContact(std::int32_t id, double x, double y) const {
    const PlacedDisk& d = placed_[static_cast<std::size_t>(id)];
    const double dx = x - d.x, dy = y - d.y, len = std::hypot(dx, dy);
    return {SupportKind::kDisk, id, dx / len, dy / len};
  }

  /// Drops the disk (x, y, r) straight down; y becomes its resting height on the highest
  /// thing below: the floor (y = r) or disk j at y_j + sqrt((r + r_j)^2 - (x - x_j)^2).
  Support fall(double x, double& y, double r, std::int32_t exclude) const {
    const double from = y;
    double best = r;
    std::int32_t best_id = -1;
    grid_.forEachBelow(x - r, x + r, from, r, best, [&](std::int32_t id) {
      if (id == exclude) return;
      const PlacedDisk& d = placed_[static_cast<std::size_t>(id)];
      const double reach = r + d.r, dx = std::abs(x - d.x);
      if (!(dx < reach)) return;
      const double landing = d.y + std::sqrt((reach - dx) * (reach + dx));
      if (landing > from + kLandingTolerance * reach) return;  // beside or above it
      if (landing > best) {
        best = landing;
        best_id = id;
      }
    });
    y = best;
    if (best_id < 0) return {SupportKind::kFloor, -1, 0.0, 1.0};
    return {SupportKind::kDisk, best_id, 0.0, 0.0};
  }

  /// Rolls the disk (x, y, r) downhill on disk `pivot`, keeping |P - C| = R = r + r_c,
  /// up to the first floor, wall or disk on its path; moves (x, y) there and returns that
  /// contact, or kind kNone at the end of the arc, level with the pivot's centre.
  /// Angles psi are measured from the upward vertical towards the rolling side s, in the
  /// mirrored frame x' = s (x - x_c), y' = y - y_c, so the roll always goes psi0 -> pi/2.
  Support roll(std::int32_t pivot, double& x, double& y, double r, std::int32_t exclude) const {
    const PlacedDisk& c = placed_[static_cast<std::size_t>(pivot)];
    const double big_r = r + c.r;
    const double s = x >= c.x ? 1.0 : -1.0;
    const double psi0 = std::atan2(s * (x - c.x), y - c.y);
    double best_psi = std::numbers::pi / 2;
    Support hit;
    double hx = big_r, hy = 0.0;  // mirrored contact point, default the arc's end

    // Floor, y' = r - y_c: on the arc when the pivot's centre is below r.
    const double floor_y = r - c.y;
    if (floor_y >= 0.0 && floor_y < big_r) {
      const double fx = std::sqrt((big_r - floor_y) * (big_r + floor_y));
      const double psi = std::atan2(fx, floor_y);
      if (psi <= best_psi) {
        best_psi = psi;
        hit = {SupportKind::kFloor, -1, 0.0, 1.0};
        hx = fx;
        hy = floor_y;
      }
    }
    // The wall on the rolling side, x' = distance to the line x = r or x = width - r.
    const double wall_x = s > 0.0 ? width_ - r - c.x : c.x - r;
    if (wall_x < big_r) {
      const double wy = std::sqrt((big_r - wall_x) * (big_r + wall_x));
      const double psi = std::atan2(wall_x, wy);
      if (psi <= best_psi) {
        best_psi = psi;
        hit = {SupportKind::kWall, -1, -s, 0.0};
        hx = wall_x;
        hy = wy;
      }
    }
    // Disks: the circle |P - C| = R enters |P - C_j| = R_j at angle psi_j - alpha, where
    // psi_j points to C_j and cos(alpha) = a / R; in Cartesian form the entry point is
    // a u + h (-u_y, u_x) with a = (d^2 + R^2 - R_j^2) / (2 d), h = sqrt(R^2 - a^2).
    const double arc_end_x = c.x + s * big_r;
    grid_.forEachNear(std::min(x, arc_end_x) - r, std::max(x, arc_end_x) + r, c.y - r, y + r,
                      [&](std::int32_t id) {
      if (id == pivot || id == exclude) return;
      const PlacedDisk& d = placed_[static_cast<std::size_t>(id)];
      const double reach = r + d.r;
      const double dx = s * (d.x - c.x), dy = d.y - c.y;
      const double dist2 = dx * dx + dy * dy, dist = std::sqrt(dist2);
      if (dist >= big_r + reach || dist <= std::abs(big_r - reach)) return;
      const double a = (dist2 + (big_r - reach) * (big_r + reach)) / (2.0 * dist);
      const double h2 = (big_r - a) * (big_r + a);
      if (!(h2 > 0.0)) return;
      const double h = std::sqrt(h2), ux = dx / dist, uy = dy / dist;
      const double qx = a * ux - h * uy, qy = a * uy + h * ux;
      const double psi = std::atan2(qx, qy);
      if (psi >= psi0 - kAngleTolerance && psi < best_psi) {
        best_psi = psi;
        hit = {SupportKind::kDisk, id, 0.0, 0.0};
        hx = qx;
        hy = qy;
      }
    });
    x = hit.kind == SupportKind::kWall ? (s > 0.0 ? width_ - r : r) : c.x + s * hx;
    y = hit.kind == SupportKind::kFloor ? r : c.y + hy;
    return hit;
  }

  const std::vector<double>& radii_;
  double width_;
  DiskGrid grid_;
  std::vector<PlacedDisk> placed_;
};

/// Area of the disk (centre height yc, radius r) below the line y = h:
/// r^2 (t sqrt(1 - t^2) + asin t + pi/2), t = (h - yc) / r clamped to [-1, 1].
double areaBelow(const PlacedDisk& d, double h) {
  const double t = std::clamp((h - d.y) / d.r, -1.0, 1.0);
  return d.r * d.r * (t * std::sqrt(1.0 - t * t) + std::asin(t) + std::numbers::pi / 2);
}

void checkBox(const std::vector<double>& radii, double width) {
  if (!(width > 0.0) || !std::isfinite(width)) {
    throw InputError("ballistic deposition: box width must be positive and finite, got " +
                     std::to_string(width) + " m");
  }
  if (radii.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) {
    throw InputError("ballistic deposition: too many disks (" + std::to_string(radii.size()) +
                     ")");
  }
  for (std::size_t i = 0; i < radii.size(); ++i) {
    const double r = radii[i];
    if (!(r > 0.0) || !std::isfinite(r) || 2.0 * r > width) {
      throw InputError("ballistic deposition: disk " + std::to_string(i) + " has radius " +
                       std::to_string(r) + " m; radii must be positive and a diameter must "
                       "fit in the box width " + std::to_string(width) + " m");
    }
  }
}

}  // namespace

std::vector<PlacedDisk> depositBallistic(const std::vector<double>& radii, double width,
                                         Rng& rng) {
  checkBox(radii, width);
  Depositor depositor(radii, width);
  for (double r : radii) depositor.place(rng.uniform(r, width - r));
  return depositor.take();
}

std::vector<PlacedDisk> depositBallisticAt(const std::vector<double>& radii,
                                           const std::vector<double>& drop_x, double width) {
  checkBox(radii, width);
  if (drop_x.size() != radii.size()) {
    throw InputError("ballistic deposition: " + std::to_string(drop_x.size()) +
                     " drop positions for " + std::to_string(radii.size()) + " disks");
  }
  Depositor depositor(radii, width);
  for (std::size_t i = 0; i < radii.size(); ++i) {
    if (!(drop_x[i] >= radii[i] && drop_x[i] <= width - radii[i])) {
      throw InputError("ballistic deposition: disk " + std::to_string(i) + " dropped at x = " +
                       std::to_string(drop_x[i]) + " m, outside [r, width - r]");
    }
    depositor.place(drop_x[i]);
  }
  return depositor.take();
}

double packingFraction(const std::vector<PlacedDisk>& disks, double width, double y_bottom,
                       double y_top) {
  if (!(width > 0.0) || !(y_top > y_bottom)) {
    throw InputError("packing fraction: need width > 0 and y_top > y_bottom, got width " +
                     std::to_string(width) + " m, band [" + std::to_string(y_bottom) + ", " +
                     std::to_string(y_top) + "] m");
  }
  double area = 0.0;
  for (const PlacedDisk& d : disks) {
    if (d.y + d.r <= y_bottom || d.y - d.r >= y_top) continue;
    area += areaBelow(d, y_top) - areaBelow(d, y_bottom);
  }
  return area / (width * (y_top - y_bottom));
}

double packingFraction(const std::vector<PlacedDisk>& disks, double width, double y_top) {
  return packingFraction(disks, width, 0.0, y_top);
}

double pileTop(const std::vector<PlacedDisk>& disks) {
  double top = 0.0;
  for (const PlacedDisk& d : disks) top = std::max(top, d.y + d.r);
  return top;
}

}  // namespace crater
