// A synthetic bed for the renderer and viewer benchmarks: no simulation needed to get a
// 16k-disk state with contacts and forces to draw.
#pragma once

#include <algorithm>
#include <cmath>
#include <random>

#include "core/snapshot.hpp"

namespace crater {

// n grains (diameters 1.2..1.8 mm) on a jittered triangular lattice in a box of the
// reference scene's proportions (0.24 x 0.5 m at 16k grains), a projectile on top, and a
// contact with an exponentially distributed normal force to each lattice neighbour, so force
// colours and chains have something to show.
inline Snapshot randomPacking(int n, unsigned seed = 1) {
  Snapshot s;
  const double spacing = 1.9e-3;  // lattice pitch [m], above the largest diameter
  const double width = 0.24 * std::sqrt(n / 16000.0);
  const int per_row = static_cast<int>(width / spacing) - 1;
  const int rows = (n + per_row - 1) / per_row;
  s.box_width = width;
  s.box_height = std::max(2.08 * width, rows * spacing * 0.866 + 0.05);
  s.wall_left = s.wall_right = s.wall_bottom = true;
  s.thickness = 1.5e-3;
  s.kn = 2.5e6;
  s.time = 3.2e-3;
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> jitter(-0.04e-3, 0.04e-3), diameter(1.2e-3, 1.8e-3);
  std::exponential_distribution<float> force(1.0f / 0.02f);  // mean 0.02 N
  auto add = [&](double x, double y, double r, BodyKind kind) {
    s.id.push_back(static_cast<std::uint32_t>(s.x.size()));
    s.kind.push_back(kind);
    s.x.push_back(x);
    s.y.push_back(y);
    s.vx.push_back(static_cast<float>(jitter(random) * 1e4));
    s.vy.push_back(static_cast<float>(jitter(random) * 1e4));
    s.omega.push_back(0.0f);
    s.angle.push_back(0.0f);
    s.radius.push_back(static_cast<float>(r));
    s.contact_force.push_back(0.0f);
  };
  for (int k = 0; k < n; ++k) {
    const int row = k / per_row, col = k % per_row;
    const double x = spacing * (col + 1.0 + 0.5 * (row % 2)) + jitter(random);
    const double y = spacing * (0.6 + 0.866 * row) + jitter(random);
    add(x, y, diameter(random) / 2, BodyKind::kGrain);
  }
  auto contact = [&](int i, int j) {
    const float f = force(random);
    s.contacts.push_back({i, j, f, 0.0f});
    s.contact_force[static_cast<std::size_t>(i)] += f;
    if (j >= 0) s.contact_force[static_cast<std::size_t>(j)] += f;
  };
  for (int k = 0; k < n; ++k) {
    const int row = k / per_row, col = k % per_row;
    if (col + 1 < per_row && k + 1 < n) contact(k, k + 1);
    const int up = k + per_row;
    if (up < n) contact(k, up);
    const int diagonal = row % 2 == 0 ? up - 1 : up + 1;
    if (diagonal < n && diagonal >= (row + 1) * per_row && diagonal < (row + 2) * per_row) {
      contact(k, diagonal);
    }
    if (row == 0) contact(k, -3);
  }
  add(width / 2, spacing * (1.0 + 0.866 * rows) + 6e-3, 6e-3, BodyKind::kProjectile);
  return s;
}

}  // namespace crater
