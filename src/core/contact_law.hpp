// The contact law of the seed paper (eqs. 1-3), as pure functions the force loops call and
// the tests call directly.
//
// Normal:     F_n = max(0, k_n delta + gamma v_n)            (damped linear spring, never attractive)
//             gamma = 2 zeta sqrt(m* k_n), zeta from the clipped model (restitution_model.hpp)
// Tangential: xi += v_t dt;  F_t = -k_t xi, capped |F_t| <= mu F_cap, F_cap = k_n delta
//             ("elastic", seed eq. 3) or F_n ("total"); when sliding, xi is cut back to the cap.
// delta > 0 is the overlap [m], v_n > 0 the approach speed [m/s], v_t the tangential slip
// speed of body i relative to j at the contact point [m/s].
// The CRATER_MUTATION_* blocks are deliberate faults that only scripts/mutations.sh builds
// (CMake option CRATER_MUTATION); they act on the wall contacts, which these functions give.
#pragma once

#include <algorithm>
#include <cmath>

namespace crater {

enum class FrictionCap { kElastic, kTotal };

/// The law of one kind of pair (grain-grain, or body-wall).
struct ContactLaw {
  double kn = 0.0;        ///< normal stiffness k_n [N/m]
  double kt = 0.0;        ///< tangential stiffness k_t [N/m]
  double mu = 0.0;        ///< Coulomb friction coefficient [-]
  double zeta = 0.0;      ///< damping ratio from the restitution [-]
  FrictionCap cap = FrictionCap::kElastic;
  bool onset_correction = true;

  /// Whether the law has a tangential force at all: the one test that decides the
  /// friction instance of the force loops, the lists' tangential history and the torques.
  bool frictional() const { return mu > 0.0; }

  /// gamma = 2 zeta sqrt(m* k_n) [kg/s] for a pair of effective mass m* [kg].
  double dashpot(double effective_mass) const {
    return 2.0 * zeta * std::sqrt(effective_mass * kn);
  }
};

struct ContactForce {
  double normal = 0.0;             ///< F_n >= 0, repulsive [N]
  double tangential = 0.0;         ///< F_t on body i along the tangent t [N]
  double normal_dissipation = 0.0; ///< energy lost in the dashpot this step [J]
  double slip_dissipation = 0.0;   ///< energy lost in the slider this step [J]
};

/// Contact edges. Each force sample stands for the impulse over one step centred on it,
/// but a contact begins s before the sample that first sees it (0 < s <= dt; s =
/// delta / v_n with the drift speed that made the overlap). Taking the sample at face
/// value makes the restitution error first order in dt and lets energy wander with e = 1.
/// The corrections below give the first sample the impulse the contact really had in its
/// window and the one before. since_onset < 0 means "not the first step".
///
/// The dashpot acted for dt/2 + s of those windows: speed v_n (1/2 + s/dt).
inline double dashpotSpeed(double vn, double since_onset, double dt) {
  if (since_onset < 0.0) return vn;
  return vn * (0.5 + std::min(since_onset, dt) / dt);
}

/// The spring: the sample k delta gives k v s dt, where the spring really gave
/// k v (s + dt/2)^2 / 2; the difference, as a force over one step, is
/// k v (s - dt/2)^2 / (2 dt). The same holds, mirrored, on the first step after a contact
/// ends with the spring still loaded (e = 1), with s the time since it ended.
/// Also gives the time since a contact edge from the overlap (or gap) `delta` made at
/// drift speed `speed`; negative when the bodies were not moving in that sense.
inline double sinceEdge(double delta, double speed, double dt, bool correction) {
  if (!correction || !(speed > 0.0)) return -1.0;
  return std::min(delta / speed, dt);
}

inline double edgeSpringForce(double kn, double since_edge, double speed, double dt) {
  const double s = std::min(since_edge, dt) - 0.5 * dt;
  return kn * speed * s * s / (2.0 * dt);
}

/// Normal force and dashpot dissipation for overlap delta > 0 [m], approach speed vn [m/s];
/// onset_speed [m/s]: on a contact's first step, the drift speed that made the overlap
/// (> 0); otherwise 0.
/// The dissipated power is (F_n - k_n delta) v_n: with the force clipped at zero it is the
/// elastic energy given up while the bodies part freely.
inline void normalForce(const ContactLaw& law, double gamma, double delta, double vn, double dt,
                        double onset_speed, ContactForce& out) {
  double elastic = law.kn * delta;
  const double since_onset = sinceEdge(delta, onset_speed, dt, law.onset_correction);
  if (since_onset >= 0.0) elastic += edgeSpringForce(law.kn, since_onset, onset_speed, dt);
  const double total = elastic + gamma * dashpotSpeed(vn, since_onset, dt);
#if defined(CRATER_MUTATION_NO_CLIP)  // scripts/mutations.sh: the force may attract
  out.normal = total;
#else
  out.normal = std::max(0.0, total);
#endif
  out.normal_dissipation = (out.normal - elastic) * vn * dt;
}

/// Advances the tangential displacement xi [m] by the slip speed vt [m/s] over dt and
/// returns the capped spring force; needs out.normal from normalForce.
inline void tangentialForce(const ContactLaw& law, double delta, double vt, double dt,
                            double& xi, ContactForce& out) {
  xi += vt * dt;
#if defined(CRATER_MUTATION_WRONG_MU)  // scripts/mutations.sh: mu 2 % too large
  const double mu = 1.02 * law.mu;
#else
  const double mu = law.mu;
#endif
#if defined(CRATER_MUTATION_CAP_SWAPPED)  // scripts/mutations.sh: each cap acts as the other
  const bool elastic_cap = law.cap != FrictionCap::kElastic;
#else
  const bool elastic_cap = law.cap == FrictionCap::kElastic;
#endif
  const double cap_force = mu * (elastic_cap ? law.kn * delta : out.normal);
  const double spring = law.kt * std::abs(xi);
  if (spring > cap_force) {
    const double kept = cap_force / law.kt;  // |xi| after sliding
    out.slip_dissipation = cap_force * (std::abs(xi) - kept);
    xi = std::copysign(kept, xi);
  } else {
    out.slip_dissipation = 0.0;
  }
  out.tangential = -law.kt * xi;
}

/// Elastic energy stored in one contact [J].
inline double contactElasticEnergy(const ContactLaw& law, double delta, double xi) {
  return 0.5 * law.kn * delta * delta + 0.5 * law.kt * xi * xi;
}

}  // namespace crater
