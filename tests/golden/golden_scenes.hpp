// Small scenes built by hand as snapshots, for the golden-image tests: every value (positions,
// radii, forces) is chosen here, so a picture depends on the renderer alone.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "core/snapshot.hpp"

namespace crater::golden {

/// Appends one body; returns its index.
inline int addBody(Snapshot& s, double x, double y, double radius,
                   BodyKind kind = BodyKind::kGrain, float vx = 0.0f, float vy = 0.0f,
                   float angle = 0.0f) {
  s.id.push_back(static_cast<std::uint32_t>(s.x.size()));
  s.kind.push_back(kind);
  s.x.push_back(x);
  s.y.push_back(y);
  s.vx.push_back(vx);
  s.vy.push_back(vy);
  s.omega.push_back(0.0f);
  s.angle.push_back(angle);
  s.radius.push_back(static_cast<float>(radius));
  s.contact_force.push_back(0.0f);
  return static_cast<int>(s.x.size()) - 1;
}

/// Adds a contact and its normal force to both bodies' contact_force sums (j < 0: a wall).
inline void addContact(Snapshot& s, int i, int j, float normal_force) {
  s.contacts.push_back({i, j, normal_force, 0.0f});
  s.contact_force[static_cast<std::size_t>(i)] += normal_force;
  if (j >= 0) s.contact_force[static_cast<std::size_t>(j)] += normal_force;
}

/// A grid of touching disks of radius r from the box's bottom-left corner, `columns` wide and
/// `rows` high; returns their indices, row by row from the bottom.
inline std::vector<int> addGrid(Snapshot& s, int columns, int rows, double r) {
  std::vector<int> indices;
  for (int k = 0; k < columns * rows; ++k) {
    indices.push_back(addBody(s, r + 2 * r * (k % columns), r + 2 * r * (k / columns), r));
  }
  return indices;
}

inline Snapshot emptyBox(double width, double height, double time = 0.0) {
  Snapshot s;
  s.time = time;
  s.box_width = width;
  s.box_height = height;
  s.wall_left = s.wall_right = s.wall_bottom = true;
  s.thickness = 1.5e-3;
  s.kn = 2.5e6;
  return s;
}

/// Three 4 mm disks in a 30 x 22.5 mm box: two on the floor, one resting on both.
/// Contact-force sums: A (left) 1.85 N, B (right) 1.05 N, C (top) 0.9 N.
inline Snapshot threeDisks() {
  Snapshot s = emptyBox(0.030, 0.0225, 1.25e-3);
  const double r = 4.0e-3;
  const int a = addBody(s, 0.011, r, r);
  const int b = addBody(s, 0.019, r, r);
  const int c = addBody(s, 0.015, r + std::sqrt(3.0) * r, r);
  addContact(s, c, a, 0.6f);
  addContact(s, c, b, 0.3f);
  addContact(s, a, b, 0.25f);
  addContact(s, a, -3, 1.0f);
  addContact(s, b, -3, 0.5f);
  return s;
}

/// A triangle of 10 disks (rows of 4, 3, 2, 1) on the floor of a 40 x 30 mm box, with a
/// projectile of 5 mm radius on top turned by `angle`; forces grow toward the bottom.
inline Snapshot pile(float angle = 0.6f) {
  Snapshot s = emptyBox(0.040, 0.030, 2.5e-3);
  const double r = 3.0e-3, dy = std::sqrt(3.0) * r;
  int index[4][4] = {};
  for (int row = 0; row < 4; ++row) {
    for (int k = 0; k < 4 - row; ++k) {
      index[row][k] = addBody(s, 0.020 - (3 - row) * r + 2 * r * k, r + row * dy, r);
    }
  }
  for (int k = 0; k < 4; ++k) addContact(s, index[0][k], -3, 0.8f + 0.1f * static_cast<float>(k));
  for (int row = 1; row < 4; ++row) {
    for (int k = 0; k < 4 - row; ++k) {
      const float f = 0.2f * static_cast<float>(4 - row);
      addContact(s, index[row][k], index[row - 1][k], f);
      addContact(s, index[row][k], index[row - 1][k + 1], f * 0.7f);
    }
  }
  for (int k = 0; k < 3; ++k) addContact(s, index[0][k], index[0][k + 1], 0.05f);
  const double rp = 5.0e-3;
  const int p = addBody(s, 0.020, r + 3 * dy + r + rp, rp, BodyKind::kProjectile, 0.0f, -3.0f,
                        angle);
  addContact(s, p, index[3][0], 0.9f);
  return s;
}

}  // namespace crater::golden
