// The geometry of a contact: from the two bodies' positions, radii and velocities to what the
// contact law (contact_law.hpp) reads. Written once, templated on the number type (double,
// or a wide type of wide.hpp for many pairs at a time), for body-body pairs and for a body
// against a wall; the force loops, the elastic energy and the snapshot's force query all
// take it from here.
#pragma once

#include <cstdint>

#include "core/particles.hpp"
#include "core/walls.hpp"
#include "core/wide_scalar.hpp"

namespace crater {

template <class V>
using MaskOf = decltype(V() < V());

/// Where a contact stands: its normal, overlap and the relative speeds along n and t.
template <class V>
struct ContactGeometry {
  V nx, ny;        ///< unit normal from body a towards b (or the wall)
  V delta;         ///< overlap [m]; minus the gap when apart
  V approach;      ///< drift speed along n, > 0 closing [m/s]
  V vn;            ///< predicted speed along n, > 0 closing [m/s]
  V vt;            ///< slip speed of a's contact point relative to b's along t = z x n [m/s]
  MaskOf<V> contact;
};

/// The geometry of pairs from b - a differences: dx = x_b - x_a, dy [m]; radii ra, rb [m];
/// (rvx, rvy) = v_a - v_b drift velocity, (pvx, pvy) the same of the predicted velocities
/// [m/s]; spin = omega_a r_a + omega_b r_b [m/s] (read with friction only). The pair touches
/// when d^2 < (r_a + r_b)^2; d is kept above 1e-300 so that the normal of two bodies at one
/// point is finite (the pair is then pushed along whatever direction the rounding gives).
template <bool kFriction, class V>
inline ContactGeometry<V> pairGeometry(V dx, V dy, V ra, V rb, V rvx, V rvy, V pvx, V pvy, V spin) {
  ContactGeometry<V> g;
  const V reach = ra + rb;
  const V d2 = dx * dx + dy * dy;
  g.contact = d2 < reach * reach;
  const V d = maxOf(sqrtOf(d2), V(1e-300));
  const V inv_d = V(1.0) / d;
  g.nx = dx * inv_d;
  g.ny = dy * inv_d;
  g.delta = reach - d;
  g.approach = rvx * g.nx + rvy * g.ny;
  g.vn = pvx * g.nx + pvy * g.ny;
  if constexpr (kFriction) {
    g.vt = -rvx * g.ny + rvy * g.nx + spin;
  } else {
    g.vt = V(0.0);
  }
  return g;
}

/// The geometry of bodies a < b of `p`, one pair.
template <bool kFriction>
inline ContactGeometry<double> pairGeometry(const Particles& p, std::uint32_t a, std::uint32_t b) {
  return pairGeometry<kFriction>(
      p.x[b] - p.x[a], p.y[b] - p.y[a], p.radius[a], p.radius[b], p.vx[a] - p.vx[b], p.vy[a] - p.vy[b],
      p.vx_pred[a] - p.vx_pred[b], p.vy_pred[a] - p.vy_pred[b],
      kFriction ? p.omega[a] * p.radius[a] + p.omega[b] * p.radius[b] : 0.0);
}

/// The geometry of body a against wall w (a body of infinite mass at rest): delta = r -
/// (distance to the wall's plane); touching unless delta <= 0.
template <bool kFriction>
inline ContactGeometry<double> wallGeometry(const Particles& p, const Walls& walls, std::uint32_t a, int w) {
  ContactGeometry<double> g;
  g.delta = p.radius[a] - walls.distance(w, p.x[a], p.y[a]);
  g.contact = !(g.delta <= 0.0);
  const auto [nx, ny] = Walls::normal(w);  // from the body towards the wall
  g.nx = nx;
  g.ny = ny;
  g.approach = p.vx[a] * nx + p.vy[a] * ny;
  g.vn = p.vx_pred[a] * nx + p.vy_pred[a] * ny;
  g.vt = kFriction ? -p.vx[a] * ny + p.vy[a] * nx + p.omega[a] * p.radius[a] : 0.0;
  return g;
}

}  // namespace crater
