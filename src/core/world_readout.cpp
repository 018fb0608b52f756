// What the world gives to its readers outside the step, and takes back: the stored state
// (exportState, restore: a checkpoint's bodies, lists and energy accounts), the snapshot
// (positions, velocities and each contact's forces, for frames and the Python module) and
// the state hash (the bits of every body's position and velocity, for determinism tests).
// Each reader does the pending half-kick first (settle), so it sees the state at time().
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <utility>
#include <vector>

#include "core/errors.hpp"
#include "core/material_table.hpp"
#include "core/world.hpp"

namespace crater {
namespace {

// The velocity u that drifted each body over the latest step, x(t) = x(t - dt) + dt u
// [m/s]: velocity Verlet's half-step velocity, from its closing kick v(t) = u + (dt/2) a
// with a = F/m + s g - s c u (s the body's gravity scale, c the background damping) solved
// for u; symplectic Euler's v(t) itself, and v where the latest forces came without a drift.
struct DriftVelocity {
  std::vector<double> x, y;
};
DriftVelocity driftVelocity(const Particles& p, const WorldConfig& config, double dt, bool drifted) {
  DriftVelocity u{{p.vx.begin(), p.vx.end()}, {p.vy.begin(), p.vy.end()}};
  if (!drifted || config.integrator != Integrator::kVelocityVerlet) return u;
  const double h = 0.5 * dt, gx = config.gravity.x(), gy = config.gravity.y();
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double s = p.gravity_scale[k], keep = 1.0 - h * config.background_damping * s;
    u.x[k] = (p.vx[k] - h * (p.sums[k].fx * p.inv_mass[k] + gx * s)) / keep;
    u.y[k] = (p.vy[k] - h * (p.sums[k].fy * p.inv_mass[k] + gy * s)) / keep;
  }
  return u;
}

// A listed contact as the latest forces saw it: its geometry with the drift speed along n
// (the predicted speed vn is the bodies' own), and whether the pair was apart before the
// drift (from the positions x - dt u).
struct StepContact {
  ContactGeometry<double> g;
  bool apart_before;
};
StepContact stepContact(const Particles& p, const Walls& w, const DriftVelocity& u, double dt,
                        std::uint32_t a, std::uint32_t b, bool wall) {
  if (wall) {
    StepContact c{wallGeometry<false>(p, w, a, static_cast<int>(b)), false};
    c.g.approach = u.x[a] * c.g.nx + u.y[a] * c.g.ny;
    c.apart_before = p.radius[a] - w.distance(static_cast<int>(b), p.x[a] - dt * u.x[a], p.y[a] - dt * u.y[a]) <= 0.0;
    return c;
  }
  StepContact c{pairGeometry<false>(p, a, b), false};
  const double rvx = u.x[a] - u.x[b], rvy = u.y[a] - u.y[b];
  c.g.approach = rvx * c.g.nx + rvy * c.g.ny;
  const double dx = p.x[b] - p.x[a] + dt * rvx, dy = p.y[b] - p.y[a] + dt * rvy;
  const double reach = p.radius[a] + p.radius[b];
  c.apart_before = !(dx * dx + dy * dy < reach * reach);
  return c;
}

}  // namespace

WorldState World::exportState() const {
  if (!started_) throw std::logic_error("World::exportState before start()");
  settle();
  return {particles_,         index_of_id_,         constrained_,   dt_,
          min_radius_,        time_,                steps_,         last_stats_,
          max_overlap_seen_,  dissipated_normal_,   dissipated_friction_,
          external_work_,     last_external_work_,  reference_energy_,
          neighbours_.exportState()};
}

void World::restore(WorldState s) {
  if (started_) throw std::logic_error("World::restore after start()");
  const std::size_t n = s.particles.size();
  const Particles& q = s.particles;
  const bool sizes_agree =
      s.index_of_id.size() == n && q.id.size() == n && q.kind.size() == n &&
      q.rotation.size() == n && q.vx.size() == n && q.vy.size() == n && q.vx_pred.size() == n &&
      q.vy_pred.size() == n && q.omega.size() == n && q.angle.size() == n && q.sums.size() == n &&
      q.radius.size() == n && q.mass.size() == n &&
      q.inv_mass.size() == n && q.inv_inertia.size() == n && q.gravity_scale.size() == n &&
      q.material.size() == n && q.y.size() == n;
  bool indices_fit = sizes_agree;
  for (std::size_t k = 0; indices_fit && k < n; ++k) {
    indices_fit = s.index_of_id[k] < n && q.id[s.index_of_id[k]] == k;
  }
  // A frictionless law's lists keep no tangential history (PairList::keep_history).
  auto fits = [&](const PairList& list, std::size_t j_limit, const ContactLaw& law) {
    const std::size_t history = law.frictional() ? list.size() : 0;
    bool ok = list.j.size() == list.size() && list.gamma.size() == list.size() &&
              list.xi.size() == history && list.touching.size() == list.size();
    for (std::size_t k = 0; ok && k < list.size(); ++k) ok = list.i[k] < n && list.j[k] < j_limit;
    return ok;
  };
  const NeighbourState& nb = s.neighbours;
  indices_fit = indices_fit && fits(nb.small_pairs, n, config_.body_law) &&
                fits(nb.large_pairs, n, config_.body_law) &&
                fits(nb.small_walls, 4, config_.wall_law) && fits(nb.large_walls, 4, config_.wall_law) && nb.is_large.size() == n &&
                nb.small_ref_x.size() == nb.small.size() && nb.small_ref_y.size() == nb.small.size() &&
                nb.large_ref_x.size() == nb.large.size() && nb.large_ref_y.size() == nb.large.size();
  for (const std::vector<std::uint32_t>* members : {&nb.small, &nb.large, &std::as_const(s.constrained)}) {
    for (std::size_t k = 0; indices_fit && k < members->size(); ++k) indices_fit = (*members)[k] < n;
  }
  if (!indices_fit) throw InputError("the stored world state is inconsistent (body arrays disagree)");
  particles_ = std::move(s.particles);
  index_of_id_ = std::move(s.index_of_id);
  constrained_ = std::move(s.constrained);
  dt_ = s.dt;
  min_radius_ = s.min_radius;
  time_ = s.time;
  steps_ = s.steps;
  last_stats_ = s.last_stats;
  max_overlap_seen_ = s.max_overlap_seen;
  dissipated_normal_ = s.dissipated_normal;
  dissipated_friction_ = s.dissipated_friction;
  external_work_ = s.external_work;
  last_external_work_ = s.last_external_work;
  reference_energy_ = s.reference_energy;
  neighbours_.restore(std::move(s.neighbours), config_.walls, config_.body_law, config_.wall_law);
  neighbours_.setPartialBuilds(config_.neighbours.partial_builds);
  torques_ = config_.body_law.frictional() || config_.wall_law.frictional();
  neighbours_.setThreads(config_.threads);
  started_ = true;
  forces_after_drift_ = steps_ > 0;  // a checkpoint is taken between steps
}

Snapshot World::snapshot(bool with_contacts) const {
  settle();
  const Particles& p = particles_;
  Snapshot s;
  s.time = time_;
  const Walls& w = config_.walls;
  s.box_width = w.width;
  s.box_height = w.height;
  s.wall_left = w.present[kWallLeft];
  s.wall_right = w.present[kWallRight];
  s.wall_bottom = w.present[kWallBottom];
  s.wall_top = w.present[kWallTop];
  s.thickness = config_.thickness;
  s.kn = config_.body_law.kn;
  s.id = p.id;
  s.kind = p.kind;
  s.x.assign(p.x.begin(), p.x.end());
  s.y.assign(p.y.begin(), p.y.end());
  auto to_float = [](const auto& v) { return std::vector<float>(v.begin(), v.end()); };
  s.vx = to_float(p.vx);
  s.vy = to_float(p.vy);
  s.omega = to_float(p.omega);
  s.angle = to_float(p.angle);
  s.radius = to_float(p.radius);
  s.contact_force = to_float(p.sumColumn(&ContactSums::contact_force));
  if (!with_contacts || !started_) return s;
  const DriftVelocity u = driftVelocity(p, config_, dt_, forces_after_drift_);
  auto add_pairs = [&](const PairList& list, const ContactLaw& law, bool walls) {
    for (std::size_t k = 0; k < list.size(); ++k) {
      const std::uint32_t a = list.i[k], b = list.j[k];
      const StepContact contact = stepContact(p, w, u, dt_, a, b, walls);
      const ContactGeometry<double>& g = contact.g;
      if (g.delta <= 0.0) continue;
      const double r_star = walls ? p.radius[a] : p.radius[a] * p.radius[b] / (p.radius[a] + p.radius[b]);
      const ContactLaw pair_law = walls ? law : lawOfBodies(law, p, a, b);
      const double gamma = walls ? list.gamma[k] : dashpotOfBodies(law, p, a, b, list.gamma[k]);
      // After start() every listed pair is new; after a stiffness change the pairs keep
      // their states, and one that touched for the first time then counts as touching.
      const bool first_step = forces_after_drift_ ? contact.apart_before : steps_ == 0;
      const double kt = pair_law.hertz ? pair_law.mindlin * std::sqrt(r_star * g.delta) : pair_law.kt;
      SnapshotContact c;
      c.i = static_cast<std::int32_t>(a);
      c.j = walls ? -1 - static_cast<std::int32_t>(b) : static_cast<std::int32_t>(b);
      c.normal_force = static_cast<float>(normalForce(pair_law, gamma, g, first_step, dt_, r_star));
      c.tangential_force = static_cast<float>(-kt * list.history(k));
      s.contacts.push_back(c);
    }
  };
  add_pairs(neighbours_.bodyPairs(), config_.body_law, false);
  add_pairs(neighbours_.largePairs(), config_.body_law, false);
  add_pairs(neighbours_.smallWallPairs(), config_.wall_law, true);
  add_pairs(neighbours_.largeWallPairs(), config_.wall_law, true);
  return s;
}

std::uint64_t World::stateHash() const {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](const void* data, std::size_t bytes) {
    const auto* c = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < bytes; ++k) {
      h ^= c[k];
      h *= 1099511628211ull;
    }
  };
  settle();
  const Particles& p = particles_;
  mix(&steps_, sizeof steps_);
  for (std::uint32_t id = 0; id < index_of_id_.size(); ++id) {
    const std::uint32_t k = index_of_id_[id];
    const double v[6] = {p.x[k], p.y[k], p.vx[k], p.vy[k], p.omega[k], p.angle[k]};
    mix(v, sizeof v);
  }
  return h;
}

}  // namespace crater
