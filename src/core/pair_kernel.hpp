// The force of one body-body pair of a list, as a pure function of the pair's state: what
// the serial loop adds at once and the threaded loop stores per pair and gathers per body.
// One definition for both, so that they add the very same numbers (bit-identical runs for
// any number of threads).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "core/contact_law.hpp"
#include "core/pair_list.hpp"
#include "core/particles.hpp"

namespace crater {

// PairList::touching states: apart, touching with a repulsive force, touching but clipped.
constexpr std::uint8_t kPairApart = 0, kPairLoaded = 1, kPairClipped = 2;

/// Pairs per block of a force loop. The energy a step dissipates is summed per block, then
/// the blocks in order, by the serial and the threaded loop alike: a floating-point sum
/// depends on its order, and this order does not depend on the number of threads.
constexpr std::size_t kPairBlock = 1024;

/// Raw views of the arrays a force loop touches. __restrict tells the compiler that the
/// force arrays it writes never alias the positions it reads, so those stay in registers
/// instead of being reloaded after every store (measured: see bench/core_bench).
struct BodyArrays {
  const double* __restrict x;
  const double* __restrict y;
  const double* __restrict vx;
  const double* __restrict vy;
  const double* __restrict vx_pred;
  const double* __restrict vy_pred;
  const double* __restrict omega;
  const double* __restrict radius;
  double* __restrict fx;
  double* __restrict fy;
  double* __restrict torque;
  double* __restrict contact_force;

  explicit BodyArrays(Particles& p)
      : x(p.x.data()), y(p.y.data()), vx(p.vx.data()), vy(p.vy.data()),
        vx_pred(p.vx_pred.data()), vy_pred(p.vy_pred.data()), omega(p.omega.data()),
        radius(p.radius.data()), fx(p.fx.data()), fy(p.fy.data()), torque(p.torque.data()),
        contact_force(p.contact_force.data()) {}
};

/// What one pair gives: a gets (fx, fy), b gets (-fx, -fy).
struct PairForce {
  enum Kind : std::uint8_t { kNone = 0, kEdge = 1, kContact = 2 };
  Kind kind = kNone;        ///< kEdge: a parting contact's last spring impulse, force only
  double fx = 0.0, fy = 0.0;            ///< on a [N]
  double torque_a = 0.0, torque_b = 0.0;  ///< r_a F_t, r_b F_t [N m]
  double tangential = 0.0;              ///< F_t [N], so a loop can form r F_t itself
  double normal = 0.0;                  ///< |F_n| [N]
  double normal_dissipation = 0.0, slip_dissipation = 0.0;  ///< [J]
  double overlap_ratio = 0.0;           ///< delta / min(r_a, r_b) [-]
};

/// Evaluates pair k (bodies a < b) and updates its history (xi, touching).
template <bool kFriction>
inline PairForce evaluatePair(const BodyArrays& p, std::uint32_t a, std::uint32_t b, double gamma,
                              double& xi, std::uint8_t& touching, const ContactLaw& law, double dt) {
  PairForce out;
  const double dx = p.x[b] - p.x[a];
  const double dy = p.y[b] - p.y[a];
  const double reach = p.radius[a] + p.radius[b];
  const double d2 = dx * dx + dy * dy;
  if (d2 >= reach * reach) {
    if (touching == kPairLoaded && law.onset_correction) {
      // First step apart after a contact that ended with the spring loaded (e = 1).
      const double d = std::sqrt(d2);
      const double nx = dx / d, ny = dy / d;
      const double parting = -((p.vx[a] - p.vx[b]) * nx + (p.vy[a] - p.vy[b]) * ny);
      const double since = sinceEdge(d - reach, parting, dt, true);
      if (since >= 0.0) {
        const double f = edgeSpringForce(law.kn, since, parting, dt);
        out.kind = PairForce::kEdge;
        out.fx = -(f * nx);
        out.fy = -(f * ny);
      }
    }
    if constexpr (kFriction) xi = 0.0;  // contact over: its history ends
    touching = kPairApart;
    return out;
  }
  const double d = std::max(std::sqrt(d2), 1e-300);
  const double nx = dx / d, ny = dy / d;  // from a towards b
  const double delta = reach - d;
  const double vn = (p.vx_pred[a] - p.vx_pred[b]) * nx + (p.vy_pred[a] - p.vy_pred[b]) * ny;
  ContactForce f;
  const double onset_speed =
      touching == kPairApart ? (p.vx[a] - p.vx[b]) * nx + (p.vy[a] - p.vy[b]) * ny : 0.0;
  normalForce(law, gamma, delta, vn, dt, onset_speed, f);
  touching = f.normal > 0.0 ? kPairLoaded : kPairClipped;
  out.kind = PairForce::kContact;
  out.fx = -f.normal * nx;
  out.fy = -f.normal * ny;
  if constexpr (kFriction) {
    // Slip of a's contact point relative to b's, along t = z x n, over the step.
    const double dvx = p.vx[a] - p.vx[b];
    const double dvy = p.vy[a] - p.vy[b];
    const double vt = -dvx * ny + dvy * nx + p.omega[a] * p.radius[a] + p.omega[b] * p.radius[b];
    tangentialForce(law, delta, vt, dt, xi, f);
    out.fx += -f.tangential * ny;
    out.fy += f.tangential * nx;
    out.torque_a = p.radius[a] * f.tangential;
    out.torque_b = p.radius[b] * f.tangential;
    out.tangential = f.tangential;
    out.slip_dissipation = f.slip_dissipation;
  }
  out.normal = f.normal;
  out.normal_dissipation = f.normal_dissipation;
  out.overlap_ratio = delta / std::min(p.radius[a], p.radius[b]);
  return out;
}

}  // namespace crater
