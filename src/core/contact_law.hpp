// The contact law of the seed paper (eqs. 1-3), written once: stateless functions templated
// on the number type, double for one contact at a time (walls, the snapshot's force query,
// the kernel's tail) or a wide type (wide.hpp) for many pairs at a time (pair_kernel.hpp).
// Every force of the engine comes from contactLaw below.
//
// Normal:     F_n = max(0, F_s(delta) + gamma v_n)       (damped spring, never attractive)
//             F_s = k_n delta (LinearNormal); gamma = 2 zeta sqrt(m* k_n), zeta from the
//             clipped model (restitution_model.hpp); or Hertz's F_s = (4/3) E* a delta,
//             a = sqrt(R* delta) (HertzNormal)
// Tangential: xi += v_t dt;  F_t = -k_t xi, capped |F_t| <= mu F_cap, F_cap = F_s ("elastic",
//             seed eq. 3) or F_n ("total"); when sliding, xi is cut back to the cap.
// delta > 0 is the overlap [m], v_n > 0 the approach speed [m/s], v_t the tangential slip
// speed of body a relative to b at the contact point [m/s].
//
// Contact edges. Each force sample stands for the impulse over one step centred on it, but a
// contact begins s before the sample that first sees it (0 < s <= dt; s = delta / v with
// the drift speed v that made the overlap). Taking the sample at face value makes the
// restitution error first order in dt and lets energy wander with e = 1. On a contact's
// first step the spring gets k_n v (s - dt/2)^2 / (2 dt) more (the impulse k_n v (s +
// dt/2)^2 / 2 it really had, less the sample's k_n v s dt), and the dashpot acts at the speed
// v_n (1/2 + s/dt) (for dt/2 + s of the step). The same spring impulse, mirrored, is given on
// the first step after a loaded contact ends (e = 1), with s the time since it ended.
//
// The law is branch-free: every lane is evaluated as if touching, and selects keep what its
// state asks for (apart, first step, touching, sliding, the first step apart after a loaded
// contact). A wide backend may skip the edge terms in a group where no lane has an edge.
//
// A second normal law is a policy like LinearNormal (its spring force, which is also the
// elastic cap, dashpot coefficient, edge impulse, tangential stiffness and stored energy)
// passed as contactLaw's Normal parameter; loops that do not ask for it instantiate
// LinearNormal only and pay nothing.
//
// The CRATER_MUTATION_* blocks are deliberate faults that only scripts/mutations.sh builds
// (CMake option CRATER_MUTATION); they act on every contact.
#pragma once

#include <cmath>
#include <cstdint>
#include <memory>

#include "core/pair_geometry.hpp"
#include "core/wide_scalar.hpp"

namespace crater {

enum class FrictionCap { kElastic, kTotal };

struct MaterialTable;  // core/material_table.hpp: the constants of each pair of materials

/// The law of one kind of pair (grain-grain, or body-wall).
struct ContactLaw {
  double kn = 0.0;        ///< normal stiffness k_n [N/m]
  double kt = 0.0;        ///< tangential stiffness k_t [N/m]
  double mu = 0.0;        ///< Coulomb friction coefficient [-]
  double zeta = 0.0;      ///< damping ratio from the restitution [-]
  FrictionCap cap = FrictionCap::kElastic;
  bool onset_correction = true;
  /// LAMMPS's gran/hooke/history (contact.damping: lammps): the dashpot m* gamma_n acts on
  /// the half-step velocity, F_n is not clipped at 0 (it may attract), the friction cap is
  /// mu |F_n|, a tangential dashpot m* gamma_t adds to the spring; no contact-edge terms.
  bool lammps = false;
  double gamma_n = 0.0;   ///< [1/s], lammps only: normal dashpot per unit effective mass
  double gamma_t = 0.0;   ///< [1/s], lammps only: tangential dashpot per unit effective mass
  /// contact.model: hertz (HertzNormal, core/hertz_model.hpp): F_s = (4/3) E* sqrt(R* delta)
  /// delta, k_t = 8 G* sqrt(R* delta), gamma = alpha sqrt(m* (4/3) E*) (R* delta)^(1/4).
  /// kn and kt are then unused by the law.
  bool hertz = false;
  double hertz_modulus = 0.0;  ///< (4/3) E* [Pa], hertz only
  double mindlin = 0.0;        ///< 8 G* [Pa], hertz only
  double alpha = 0.0;          ///< Tsuji's damping coefficient for the restitution [-], hertz only
  /// A scene with two or more materials (core/material_table.hpp): each pair of materials
  /// has its own mu, dashpot and Hertz moduli, which the pair loop reads per pair; this
  /// law's own mu, zeta, alpha and moduli are then the largest of the pairs' (the time step
  /// and the friction instance take them), and a list's dashpot is the unit one of
  /// dashpot() below. Null with one material: the law above is every pair's.
  std::shared_ptr<const MaterialTable> materials;

  /// Whether the law has a tangential force at all: the one test that decides the
  /// friction instance of the force loops, the lists' tangential history and the torques.
  bool frictional() const { return mu > 0.0; }

  /// The pair's dashpot [kg/s] for effective mass m* [kg]: 2 zeta sqrt(m* k_n), or
  /// m* gamma_n under lammps; under hertz the factor alpha sqrt(m* (4/3) E*) [kg/(s m^(1/4))]
  /// of the overlap's (R* delta)^(1/4).
  /// With a material table (non-lammps), the unit dashpot sqrt(m* k_n) (linear) or
  /// sqrt(m*) (hertz), which the pair's MaterialTable::dashpot_scale turns into its own.
  double dashpot(double effective_mass) const {
    if (lammps) return effective_mass * gamma_n;
    if (materials) [[unlikely]] return hertz ? std::sqrt(effective_mass) : std::sqrt(effective_mass * kn);
    if (hertz) return alpha * std::sqrt(effective_mass * hertz_modulus);
    return 2.0 * zeta * std::sqrt(effective_mass * kn);
  }
};

// PairList::touching states: apart, touching with a repulsive force, touching but clipped.
constexpr std::uint8_t kPairApart = 0, kPairLoaded = 1, kPairClipped = 2;

/// How the law divides by the step and by k_t. kExact divides (x / dt, x / k_t, and the
/// edge impulse k_n v s^2 / (2 dt)): the one-contact-at-a-time callers (walls, the snapshot).
/// kReciprocal multiplies by reciprocals taken once (x (1/dt), x (1/k_t), (k_n / (2 dt)) v
/// s^2): the batched pair loop, where a division a lane costs. The two differ in the last
/// bits only; each caller always uses the same one, so every run is reproducible bit for bit.
enum class Quotients { kExact, kReciprocal };

/// The law's constants in the number type V, for one step dt [s].
template <class V, Quotients kQuotients = Quotients::kReciprocal>
struct LawConstants {
  V kn, kt, mu, dt, half_dt;
  V hertz_modulus, mindlin;  ///< (4/3) E* and 8 G* [Pa] (HertzNormal)
  V edge_k;   ///< k_n (kExact) or k_n / (2 dt) (kReciprocal)
  V two_dt;   ///< 2 dt, the edge impulse's divisor (kExact)
  V inv_dt;   ///< 1 / dt (kReciprocal)
  V inv_kt;   ///< 1 / k_t (kReciprocal, with friction)
  MaskOf<V> correct;  ///< every lane: the contact-edge corrections are on
  bool elastic_cap;
  V tangential_ratio; ///< gamma_t / gamma_n (lammps): the pair's m* gamma_t from its m* gamma_n

  LawConstants(const ContactLaw& law, double step, MaskOf<V> all_lanes_on, MaskOf<V> all_lanes_off)
      : kn(law.kn), kt(law.kt), mu(law.mu), dt(step), half_dt(0.5 * step),
        hertz_modulus(law.hertz_modulus), mindlin(law.mindlin),
        edge_k(kQuotients == Quotients::kExact ? law.kn : law.kn / (2.0 * step)), two_dt(2.0 * step),
        inv_dt(1.0 / step), inv_kt(law.kt > 0.0 ? 1.0 / law.kt : 0.0),
        correct(law.onset_correction && !law.lammps ? all_lanes_on : all_lanes_off),
        elastic_cap(law.cap == FrictionCap::kElastic),
        tangential_ratio(law.lammps && law.gamma_n > 0.0 ? law.gamma_t / law.gamma_n : 0.0) {
#if defined(CRATER_MUTATION_WRONG_MU)  // scripts/mutations.sh: mu 2 % too large
    mu = V(1.02 * law.mu);
#endif
#if defined(CRATER_MUTATION_CAP_SWAPPED)  // scripts/mutations.sh: each cap acts as the other
    elastic_cap = !elastic_cap;
#endif
  }

  /// x / dt [1/s].
  V perStep(V x) const {
    if constexpr (kQuotients == Quotients::kExact) return x / dt;
    else return x * inv_dt;
  }
  /// x / k_t [m/N].
  V perTangentialStiffness(V x) const {
    if constexpr (kQuotients == Quotients::kExact) return x / kt;
    else return x * inv_kt;
  }
  /// k_n v s^2 / (2 dt) [N]: the spring impulse a sample misses at a contact edge, as a
  /// force over one step, for drift speed v [m/s] and s = since - dt/2 [s].
  V edgeForce(V speed, V s) const {
    const V f = edge_k * speed * s * s;
    if constexpr (kQuotients == Quotients::kExact) return f / two_dt;
    else return f;
  }
};

/// What the law reads of a contact besides its geometry.
template <class V>
struct ContactState {
  V gamma;  ///< dashpot [kg/s]
  V xi;     ///< tangential displacement [m] (read with friction only)
  V was;    ///< the state before the step: kPairApart, kPairLoaded or kPairClipped
  V r_star = V(0.0);  ///< R* = r_a r_b / (r_a + r_b) (R on a wall) [m] (HertzNormal only)
};

/// The linear spring of seed eq. 1, one k_n and k_t for every pair of the law: the normal
/// law's policy of contactLaw. Another normal law is a struct with the same five functions
/// (and its own energy), each given the law's constants, the contact's geometry and state.
struct LinearNormal {
  /// Whether this is LAMMPS's gran/hooke/history form (LammpsNormal below).
  static constexpr bool kLammps = false;
  /// F_s = k_n delta [N]: the spring force, and the elastic cap of the friction.
  template <class V, Quotients Q>
  static V springForce(const LawConstants<V, Q>& c, const ContactGeometry<V>& g, const ContactState<V>&) {
    return c.kn * g.delta;
  }
  /// The dashpot's coefficient gamma [kg/s]: the pair's own, whatever the overlap.
  template <class V, Quotients Q>
  static V dashpot(const LawConstants<V, Q>&, const ContactGeometry<V>&, const ContactState<V>& s) {
    return s.gamma;
  }
  /// The spring impulse a sample misses at a contact edge, as a force over one step [N],
  /// for drift speed v [m/s] and s = since - dt/2 [s]: k_n v s^2 / (2 dt).
  template <class V, Quotients Q>
  static V edgeForce(const LawConstants<V, Q>& c, V speed, V s) { return c.edgeForce(speed, s); }
  /// The tangential stiffness k_t [N/m], and x / k_t.
  template <class V, Quotients Q>
  static V tangentialStiffness(const LawConstants<V, Q>& c, const ContactGeometry<V>&, const ContactState<V>&) {
    return c.kt;
  }
  template <class V, Quotients Q>
  static V perTangentialStiffness(const LawConstants<V, Q>& c, const ContactGeometry<V>&, const ContactState<V>&,
                                  V x) {
    return c.perTangentialStiffness(x);
  }
  /// The tangential displacement the step starts from [m]: the stored one.
  template <class V, Quotients Q>
  static V history(const LawConstants<V, Q>&, const ContactGeometry<V>&, const ContactState<V>& s) {
    return s.xi;
  }
  /// Elastic energy stored in one contact [J].
  static double energy(const ContactLaw& law, double delta, double xi, double /*r_star*/) {
    return 0.5 * law.kn * delta * delta + 0.5 * law.kt * xi * xi;
  }
};

/// The linear spring with LAMMPS's gran/hooke/history damping (contact.damping: lammps): the
/// dashpot on the half-step velocity, F_n not clipped at 0, the tangential dashpot m* gamma_t.
/// A type of its own so that the restitution law's instances carry none of its terms.
struct LammpsNormal : LinearNormal {
  static constexpr bool kLammps = true;
};

/// The Hertz sphere law applied to the disks (contact.model: hertz; constants and closed
/// forms in hertz_model.hpp): with a = sqrt(R* delta) (the contact's half-width),
///   F_s = (4/3) E* a delta = K delta^(3/2),  gamma = gamma_pair sqrt(a),
///   k_t = 8 G* a (Mindlin),  gamma_pair = alpha sqrt(m* (4/3) E*) (ContactLaw::dashpot),
/// so the Tsuji dashpot alpha sqrt(m* K) delta^(1/4) gives a restitution independent of the
/// speed. The force rises smoothly from zero at contact, so the edge impulse of the linear
/// spring is not given (edgeForce is 0). Mindlin's history is rescaled as the contact
/// shrinks: xi *= a_new / a_old = sqrt(delta / delta_old) while unloading, delta_old =
/// delta - approach dt the overlap of the step before (the drift that moved the bodies).
/// A type of its own, evaluated out of line (pair_kernel.hpp), so that the linear law's
/// instances carry none of its terms.
struct HertzNormal {
  static constexpr bool kLammps = false;
  template <class V>
  static V halfWidth(const ContactGeometry<V>& g, const ContactState<V>& s) {
    return sqrtOf(s.r_star * maxOf(g.delta, V(0.0)));
  }
  template <class V, Quotients Q>
  static V springForce(const LawConstants<V, Q>& c, const ContactGeometry<V>& g, const ContactState<V>& s) {
    return c.hertz_modulus * halfWidth(g, s) * g.delta;
  }
  template <class V, Quotients Q>
  static V dashpot(const LawConstants<V, Q>&, const ContactGeometry<V>& g, const ContactState<V>& s) {
    return s.gamma * sqrtOf(halfWidth(g, s));
  }
  template <class V, Quotients Q>
  static V edgeForce(const LawConstants<V, Q>&, V, V) { return V(0.0); }
  template <class V, Quotients Q>
  static V tangentialStiffness(const LawConstants<V, Q>& c, const ContactGeometry<V>& g, const ContactState<V>& s) {
    return c.mindlin * halfWidth(g, s);
  }
  template <class V, Quotients Q>
  static V perTangentialStiffness(const LawConstants<V, Q>& c, const ContactGeometry<V>& g, const ContactState<V>& s,
                                  V x) {
    return x / maxOf(tangentialStiffness(c, g, s), V(1e-300));
  }
  template <class V, Quotients Q>
  static V history(const LawConstants<V, Q>& c, const ContactGeometry<V>& g, const ContactState<V>& s) {
    const V before = g.delta - g.approach * c.dt;
    const auto shrinking = (g.approach < V(0.0)) & (g.delta > V(0.0)) & (before > V(0.0));
    return select(shrinking, s.xi * sqrtOf(maxOf(g.delta, V(0.0)) / maxOf(before, V(1e-300))), s.xi);
  }
  /// (2/5) K delta^(5/2) + k_t xi^2 / 2 [J], K = (4/3) E* sqrt(R*).
  static double energy(const ContactLaw& law, double delta, double xi, double r_star) {
    const double a = std::sqrt(r_star * delta);
    return 0.4 * law.hertz_modulus * a * delta * delta + 0.5 * law.mindlin * a * xi * xi;
  }
};

/// What one step of the law gives a contact.
template <class V>
struct ContactResult {
  V fx, fy;              ///< force on body a [N]; apart, the edge impulse or +0.0
  V normal;              ///< F_n >= 0 [N], +0.0 apart
  V tangential;          ///< F_t on body a along t [N], +0.0 apart
  V normal_dissipation;  ///< energy lost in the dashpot this step [J], +0.0 apart
  V slip_dissipation;    ///< energy lost in the slider this step [J], +0.0 apart or sticking
  V xi;                  ///< tangential displacement after the step [m] (with friction)
  V state;               ///< the state after the step
  MaskOf<V> edge;        ///< apart, with the edge impulse of a loaded contact that ended
};

/// The spring, dashpot and slider of one step. The backend B says whether the edge terms
/// may be skipped in a group where no lane has an edge (B::kSkipsQuietLanes): without an
/// edge every select keeps the plain value and keep(.) adds +0.0, so a skipped lane has the
/// bits of the full form.
template <class B, bool kFriction, class Normal = LinearNormal, class V, Quotients Q>
inline ContactResult<V> contactLaw(const LawConstants<V, Q>& c, const ContactGeometry<V>& g,
                                   const ContactState<V>& s) {
  using M = MaskOf<V>;
  const V zero(0.0);
  const M contact = g.contact;
  const M onset = contact & (s.was == V(kPairApart)) & c.correct & (g.approach > zero);
  const M edge = (!contact) & (s.was == V(kPairLoaded)) & c.correct & (g.approach < zero);
  ContactResult<V> r;
  r.edge = edge;
  V elastic = Normal::springForce(c, g, s);
  // The dashpot's velocity: the prediction v(t) + dt a(t) along n, or under lammps the
  // half-step v(t + dt/2), the drift velocity, as velocity Verlet's force call sees it.
  const V damped_speed = Normal::kLammps ? g.approach : g.vn;
  V dashpot_speed = damped_speed, edge_fx = zero, edge_fy = zero;
  if (!B::kSkipsQuietLanes || anyLane(onset | edge)) {
    const V speed = absOf(g.approach);
    const V since = minOf(absOf(g.delta) / maxOf(speed, V(1e-300)), c.dt);
    const V impulse = Normal::edgeForce(c, speed, since - c.half_dt);
    elastic = elastic + keep(onset, impulse);
    dashpot_speed = select(onset, g.vn * (V(0.5) + c.perStep(since)), damped_speed);
    const V fe = -impulse;  // repulsive, along -n
    edge_fx = keep(edge, fe * g.nx);
    edge_fy = keep(edge, fe * g.ny);
  } else {
    elastic = elastic + zero;
  }
  const V total = elastic + Normal::dashpot(c, g, s) * dashpot_speed;
#if defined(CRATER_MUTATION_NO_CLIP)  // scripts/mutations.sh: the force may attract
  const V fn = keep(contact, total);
#else
  const V fn = Normal::kLammps ? keep(contact, total) : keep(contact, maxOf(zero, total));
#endif
  // apart 0, loaded 1, clipped 2
  r.state = keep(contact, select(fn > zero, V(kPairLoaded), V(kPairClipped)));
  r.normal = Normal::kLammps ? absOf(fn) : fn;
  // The dissipated power is (F_n - F_s) v_n: with the force clipped at zero it is the
  // elastic energy given up while the bodies part freely.
  r.normal_dissipation = keep(contact, (fn - elastic) * damped_speed * c.dt);
  V fx = -fn * g.nx, fy = -fn * g.ny;
  if constexpr (kFriction) {
    if constexpr (Normal::kLammps) {
      // gran/hooke/history: xi += v_t dt; the trial force -(k_t xi + m* gamma_t v_t); above
      // mu |F_n| it is scaled down to the cap and xi set so that k_t xi + m* gamma_t v_t
      // is the capped force (with xi = 0, no force and no history).
      const V grown = s.xi + g.vt * c.dt;
      const V kt = Normal::tangentialStiffness(c, g, s);
      const V damp = c.tangential_ratio * Normal::dashpot(c, g, s) * g.vt;  // m* gamma_t v_t [N]
      const V trial = kt * grown + damp;
      const V cap = c.mu * (c.elastic_cap ? Normal::springForce(c, g, s) : absOf(fn));
      const V size = absOf(trial);
      const M over = size > cap;
      const M moving = !(grown == zero);
      const V scale = cap / maxOf(size, V(1e-300));
      const V lag = Normal::perTangentialStiffness(c, g, s, damp);  // m* gamma_t v_t / k_t [m]
      const V spring = select(over & moving, scale * (grown + lag) - lag, grown);
      const V ft = select(over, keep(moving, -trial * scale), -trial);
      r.xi = keep(contact, spring);
      fx = fx + -ft * g.ny;
      fy = fy + ft * g.nx;
      r.tangential = keep(contact, ft);
      r.slip_dissipation = keep(contact, select(over & moving, cap * absOf(grown - spring), damp * g.vt * c.dt));
      r.fx = select(contact, fx, edge_fx);
      r.fy = select(contact, fy, edge_fy);
      return r;
    }
    const V grown = Normal::history(c, g, s) + g.vt * c.dt;
    const V cap = c.mu * (c.elastic_cap ? Normal::springForce(c, g, s) : fn);
    const V magnitude = absOf(grown);
    const V kt = Normal::tangentialStiffness(c, g, s);
    const M slide = kt * magnitude > cap;
    const V kept = Normal::perTangentialStiffness(c, g, s, cap);  // |xi| after sliding
    const V spring = select(slide, copySign(kept, grown), grown);
    r.xi = keep(contact, spring);  // a contact over has no history left
    const V ft = -kt * spring;
    fx = fx + -ft * g.ny;
    fy = fy + ft * g.nx;
    r.tangential = keep(contact, ft);
    r.slip_dissipation = keep(contact & slide, cap * (magnitude - kept));
  } else {
    r.xi = zero;
    r.tangential = zero;
    r.slip_dissipation = zero;
  }
  r.fx = select(contact, fx, edge_fx);
  r.fy = select(contact, fy, edge_fy);
  return r;
}

/// One contact's normal force F_n >= 0 [N] as a step applied it, pair at a time (the
/// snapshot's force query). g: the contact's geometry, with approach the drift speed along n
/// that moved the bodies over the step and vn the predicted speed the dashpot reads [m/s];
/// first_step: the pair was apart before the step, so the onset correction applies; r_star:
/// the pair's R* [m] (R on a wall), read by the Hertz law only.
inline double normalForce(const ContactLaw& law, double gamma, const ContactGeometry<double>& g,
                          bool first_step, double dt, double r_star = 0.0) {
  const LawConstants<double, Quotients::kExact> c(law, dt, true, false);
  const double was = first_step ? kPairApart : kPairLoaded;
  const ContactState<double> state{.gamma = gamma, .xi = 0.0, .was = was, .r_star = r_star};
  const ContactResult<double> r = law.hertz    ? contactLaw<ScalarBackend, false, HertzNormal>(c, g, state)
                                  : law.lammps ? contactLaw<ScalarBackend, false, LammpsNormal>(c, g, state)
                                               : contactLaw<ScalarBackend, false, LinearNormal>(c, g, state);
  return r.normal;
}

/// Elastic energy stored in one contact [J]; r_star: the pair's R* [m] (R on a wall), read
/// by the Hertz law only.
inline double contactElasticEnergy(const ContactLaw& law, double delta, double xi, double r_star = 0.0) {
  return law.hertz ? HertzNormal::energy(law, delta, xi, r_star) : LinearNormal::energy(law, delta, xi, r_star);
}

}  // namespace crater
