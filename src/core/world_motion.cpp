// The World's passes over the bodies and its step: the kicks and the drift of velocity
// Verlet (or symplectic Euler), fused into one pass a step (advance()), the pending closing
// half-kick that every full read of the state does first (settle()), and the tunnelling
// check. Its set-up, forces and energy are in world.cpp; its readers (the stored state,
// the snapshot, the hash) in world_readout.cpp.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <sstream>

#include "core/errors.hpp"
#include "core/parallel_chunks.hpp"
#include "core/world.hpp"

namespace crater {
namespace {
constexpr double kMaxStepTravel = 0.5;  // of the smallest radius, per step
}  // namespace

namespace {

// The closing half-kick of one body, v += h a: the operations kickRange and World::motion
// both do, so that they give the same bits.
struct Velocity {
  double vx, vy;
};
inline Velocity closingKick(const Particles& p, std::size_t k, double h, double gx, double gy,
                            double c) {
  const double drag = c * p.gravity_scale[k];
  const double ax = p.sums[k].fx * p.inv_mass[k] + gx * p.gravity_scale[k] - drag * p.vx[k];
  const double ay = p.sums[k].fy * p.inv_mass[k] + gy * p.gravity_scale[k] - drag * p.vy[k];
  return {p.vx[k] + h * ax, p.vy[k] + h * ay};
}
inline double closingSpin(const Particles& p, std::size_t k, double h, double c) {
  return p.omega[k] + h * (p.sums[k].torque * p.inv_inertia[k] - (p.inv_inertia[k] > 0 ? c : 0.0) * p.omega[k]);
}

// Raw views of the arrays the integration passes touch; restrict-qualified so that the
// loops vectorise (GCC 12 did not vectorise them through the vectors' data()).
struct MotionArrays {
  ContactSums* __restrict sums;
  const double* __restrict inv_mass;
  const double* __restrict inv_inertia;
  const double* __restrict gravity_scale;
  double* __restrict x;
  double* __restrict y;
  double* __restrict vx;
  double* __restrict vy;
  double* __restrict vx_pred;
  double* __restrict vy_pred;
  double* __restrict omega;
  double* __restrict angle;

  explicit MotionArrays(Particles& p)
      : sums(p.sums.data()), inv_mass(p.inv_mass.data()),
        inv_inertia(p.inv_inertia.data()), gravity_scale(p.gravity_scale.data()), x(p.x.data()),
        y(p.y.data()), vx(p.vx.data()), vy(p.vy.data()), vx_pred(p.vx_pred.data()),
        vy_pred(p.vy_pred.data()), omega(p.omega.data()), angle(p.angle.data()) {}
};

/// World::kickAndDriftRange: bodies [begin, end).
template <bool kPending, bool kSpin>
PassMaxima kickAndDriftBodies(const MotionArrays a, const NeighbourSearch::DriftReference ref,
                              std::size_t begin, std::size_t end, double h, double predict,
                              double dt, double gx, double gy, double c) {
  const double* __restrict ref_x = ref.x;
  const double* __restrict ref_y = ref.y;
  const std::int16_t* __restrict is_large = ref.is_large;
  ContactSums* __restrict sums = a.sums;
  const double* __restrict inv_mass = a.inv_mass;
  const double* __restrict inv_inertia = a.inv_inertia;
  const double* __restrict gravity_scale = a.gravity_scale;
  double* __restrict x = a.x;
  double* __restrict y = a.y;
  double* __restrict vx = a.vx;
  double* __restrict vy = a.vy;
  double* __restrict vx_pred = a.vx_pred;
  double* __restrict vy_pred = a.vy_pred;
  double* __restrict omega = a.omega;
  double* __restrict angle = a.angle;
  // The largest v^2 and d^2 as the largest bit patterns: u u + w w is +0 or more (never -0),
  // and for those doubles the unsigned order of the bits is the order of the values, with a
  // NaN above every number, so a NaN stops the run (checkTravel). An integer maximum
  // vectorises; a floating-point one does not without -ffinite-math-only, and neither does
  // one fed by a select (GCC 12), hence the weight 1 - is_large.
  std::uint64_t fastest = 0, farthest = 0;
  // Per body, the operations of the closing kick (closingKick), then those of the opening
  // kick and the drift, in the order the separate passes did them.
  for (std::size_t k = begin; k < end; ++k) {
    const double drag = c * gravity_scale[k];
    const double force_x = sums[k].fx * inv_mass[k] + gx * gravity_scale[k];
    const double force_y = sums[k].fy * inv_mass[k] + gy * gravity_scale[k];
    double u = vx[k], w = vy[k];
    if constexpr (kPending) {
      const double ax = force_x - drag * u, ay = force_y - drag * w;
      u = u + h * ax;
      w = w + h * ay;
    }
    const double ax = force_x - drag * u, ay = force_y - drag * w;
    vx_pred[k] = u + predict * ax;
    vy_pred[k] = w + predict * ay;
    u = u + h * ax;
    w = w + h * ay;
    vx[k] = u;
    vy[k] = w;
    double o = omega[k];
    if constexpr (kSpin) {
      const double spin_drag = inv_inertia[k] > 0 ? c : 0.0;
      if constexpr (kPending) o = o + h * (sums[k].torque * inv_inertia[k] - spin_drag * o);
      o = o + h * (sums[k].torque * inv_inertia[k] - spin_drag * o);
      omega[k] = o;
    }
    x[k] += dt * u;
    y[k] += dt * w;
    angle[k] += dt * o;
    // The sums are read for the last time: clear them for the forces the step evaluates
    // next, while their line is in the cache (a separate fill would stream them once more).
    sums[k] = ContactSums{};
    fastest = std::max(fastest, std::bit_cast<std::uint64_t>(u * u + w * w));
    // Displacement since the last small-list build (NeighbourSearch::update); 1 d^2 = d^2.
    const double ex = x[k] - ref_x[k], ey = y[k] - ref_y[k];
    const double d2 = (1.0 - is_large[k]) * (ex * ex + ey * ey);
    farthest = std::max(farthest, std::bit_cast<std::uint64_t>(d2));
  }
  return {std::bit_cast<double>(fastest), std::bit_cast<double>(farthest)};
}

}  // namespace

void World::settle() const {
  if (!kick_pending_) return;
  // Logically const: the state becomes the one step() would have left. A World that has
  // stepped was not defined const, so the cast is defined.
  World& self = const_cast<World&>(*this);
  self.kick_pending_ = false;
  self.kick(0.5 * dt_);
}

World::Motion World::motion(std::uint32_t k) const {
  const Particles& p = particles_;
  Motion m{p.x[k], p.y[k], p.vx[k], p.vy[k], p.omega[k], p.sums[k].contact_force};
  if (kick_pending_) {
    const double c = config_.background_damping;
    const Velocity v = closingKick(p, k, 0.5 * dt_, config_.gravity.x(), config_.gravity.y(), c);
    m.vx = v.vx;
    m.vy = v.vy;
    if (torques_ || c != 0.0) m.omega = closingSpin(p, k, 0.5 * dt_, c);
  }
  return m;
}

void World::kick(double h) {
  const std::size_t n = particles_.size();
  const bool spin = torques_ || config_.background_damping != 0.0;
  forEachChunk(config_.threads, n, kBodyChunk, [&](std::size_t begin, std::size_t end, std::size_t) {
    if (spin) {
      kickRange<true>(begin, end, h);
    } else {
      kickRange<false>(begin, end, h);
    }
  });
}

template <bool kSpin>
void World::kickRange(std::size_t begin, std::size_t end, double h) {
  Particles& p = particles_;
  const double gx = config_.gravity.x(), gy = config_.gravity.y();
  const double c = config_.background_damping;  // 0 outside bed preparation
  for (std::size_t k = begin; k < end; ++k) {
    // vx_pred stays the velocity the latest forces' dashpots used, so that a snapshot's
    // contact forces are the applied ones; the next predict writes it anew.
    const Velocity v = closingKick(p, k, h, gx, gy, c);
    p.vx[k] = v.vx;
    p.vy[k] = v.vy;
  }
  // Without torques and drag every spin is constant: nothing to add.
  if constexpr (kSpin) {
    for (std::size_t k = begin; k < end; ++k) p.omega[k] = closingSpin(p, k, h, c);
  }
}

double World::kickAndDrift(bool pending, double h, double predict) {
  const std::size_t n = particles_.size();
  const bool spin = torques_ || config_.background_damping != 0.0;
  auto range = [&](std::size_t begin, std::size_t end) {
    if (pending) {
      return spin ? kickAndDriftRange<true, true>(begin, end, h, predict)
                  : kickAndDriftRange<true, false>(begin, end, h, predict);
    }
    return spin ? kickAndDriftRange<false, true>(begin, end, h, predict)
                : kickAndDriftRange<false, false>(begin, end, h, predict);
  };
  // The largest bit patterns, as within a piece: a NaN is kept (in any order).
  auto larger = [](double a, double b) {
    return std::bit_cast<double>(std::max(std::bit_cast<std::uint64_t>(a), std::bit_cast<std::uint64_t>(b)));
  };
  // Each worker takes the bodies of its own pairs (the pair forces' split, the whole list
  // for one worker, or before the first forces of a restored world), in pieces from the
  // range's last bodies to its first, each in order. The pair forces that came before went
  // up the bodies and those that come next go up them again, so this pass starts on the
  // bodies whose lines the last one left in the cache and leaves the first bodies' lines
  // there for the next. Every body's operations are its own, and a maximum is exact in any
  // order (the pieces' maxima give the serial one), so the bits are the same for any team.
  const std::vector<std::size_t>& split = threaded_pairs_.bodyBorders();
  const std::vector<std::size_t> whole = {0, n};
  const std::vector<std::size_t>& borders = split.size() >= 2 && split.back() == n ? split : whole;
  chunk_maxima_.assign(rangeChunkCount(borders, kBodyChunk), PassMaxima{});
  forEachRangeShared(
      borders, kBodyChunk,
      [&](std::size_t begin, std::size_t end, std::size_t c) { chunk_maxima_[c] = range(begin, end); },
      /*descending=*/true);
  PassMaxima found;
  for (const PassMaxima& m : chunk_maxima_) {
    found.v2 = larger(found.v2, m.v2);
    found.d2 = larger(found.d2, m.d2);
  }
  // A body that moves more than half the smallest radius in one step can pass through
  // another between two force evaluations: stop rather than tunnel silently.
  if (!(std::sqrt(found.v2) * dt_ <= kMaxStepTravel * min_radius_)) checkTravel(dt_);
  return std::sqrt(found.d2);
}

template <bool kPending, bool kSpin>
PassMaxima World::kickAndDriftRange(std::size_t begin, std::size_t end, double h, double predict) {
  return kickAndDriftBodies<kPending, kSpin>(MotionArrays(particles_), neighbours_.driftReference(),
                                             begin, end, h, predict, dt_, config_.gravity.x(),
                                             config_.gravity.y(), config_.background_damping);
}

void World::checkTravel(double h) const {
  const Particles& p = particles_;
  std::size_t worst = 0;
  double speed = -1.0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double v = std::hypot(p.vx[k], p.vy[k]);
    if (!(v <= speed)) {
      speed = v;
      worst = k;
      if (std::isnan(v)) break;
    }
  }
  std::ostringstream msg;
  msg << "at t = " << time_ << " s (step " << steps_ << ") body " << p.id[worst];
  if (std::isnan(speed)) {
    msg << " has a non-finite velocity (NaN): the run blew up";
    throw NumericalFailure(msg.str());
  }
  msg << " moves " << speed * h << " m in one step (speed " << speed << " m/s), more than " << kMaxStepTravel
      << " of the smallest radius " << min_radius_
      << " m: contacts could be missed (tunnelling). Use dt <= "
      << kMaxStepTravel * min_radius_ / speed << " s, or stiffer contacts (contact.kn)";
  throw NumericalFailure(msg.str());
}

void World::step() {
  advance();
  settle();
}

void World::advance() {
  if (!started_) throw std::logic_error("World::step before start()");
  // The stages, in order: predict (the previous step's pending closing half-kick, the
  // opening one and the drift, one pass over the bodies), neighbour update, pair forces
  // with each body's wall forces, large bodies, the forces' statistics (computeForces),
  // correct (the closing half-kick, left pending to the next predict or to settle()), and
  // the energy accounts.
  const bool verlet = config_.integrator == Integrator::kVelocityVerlet;
  const double small_drift = predict();
  neighbours_.update(particles_, small_drift);
  time_ += dt_;
  ++steps_;
  computeForces(true);
  forces_after_drift_ = true;
  // Velocity Verlet's closing half-kick; symplectic Euler has none (its kick and drift
  // used the forces of the end of the previous step).
  kick_pending_ = verlet;
  dissipated_normal_ += last_stats_.normal_dissipation;
  dissipated_friction_ += last_stats_.slip_dissipation;
  external_work_ += last_external_work_;
}

double World::predict() {
  if (config_.integrator == Integrator::kVelocityVerlet) {
    // Kick-drift-kick. The forces at x(t+dt) use the half-step velocity for the slip
    // increment (it is the displacement over the step) and the predicted full-step
    // velocity v(t) + dt a(t) in the dashpot.
    const bool pending = kick_pending_;
    kick_pending_ = false;
    return kickAndDrift(pending, 0.5 * dt_, dt_);
  }
  // Symplectic Euler: v(t+dt) = v + a(x, v) dt, then x(t+dt) = x + v(t+dt) dt.
  return kickAndDrift(false, dt_, dt_);
}

}  // namespace crater
