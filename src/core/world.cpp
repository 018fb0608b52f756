// The World's set-up (bodies, the automatic time step, start and the spatial sort), its
// force evaluation and statistics, the overlap limit, the energy account and the stiffness
// change of a resumed run. The step is in world_motion.cpp; the readers of the whole state
// (the stored state, the snapshot, the hash) in world_readout.cpp.
#include "core/world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <utility>

#include "core/errors.hpp"

namespace crater {
World::World(const WorldConfig& config) : config_(config) {}

std::uint32_t World::add(const BodySpec& spec) {
  if (started_) throw std::logic_error("World::add after start()");
  const std::uint32_t id = particles_.add(spec, config_.thickness);
  index_of_id_.push_back(id);
  return id;
}

std::uint32_t World::addBody(const BodySpec& spec) {
  auto refuse = [&](const std::string& why) {
    std::ostringstream msg;
    msg << "the body added at (" << spec.x << ", " << spec.y << ") m with radius " << spec.radius
        << " m " << why;
    throw InputError(msg.str());
  };
  for (const double value : {spec.x, spec.y, spec.vx, spec.vy, spec.omega, spec.radius, spec.density}) {
    if (!std::isfinite(value)) refuse("is refused: position, velocity, omega, radius and density must be finite");
  }
  if (!(spec.radius > 0.0) || !(spec.density > 0.0)) refuse("is refused: give radius and density > 0");
  if (!started_) return add(spec);
  settle();
  const Particles& p = particles_;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double dx = p.x[k] - spec.x, dy = p.y[k] - spec.y, reach = p.radius[k] + spec.radius;
    if (!(dx * dx + dy * dy >= reach * reach)) refuse("overlaps body " + std::to_string(p.id[k]));
  }
  static const char* kWallNames[] = {"left", "right", "bottom", "top"};
  for (int w = 0; w < 4; ++w) {
    if (config_.walls.present[w] && !(config_.walls.distance(w, spec.x, spec.y) >= spec.radius)) {
      refuse(std::string("overlaps the ") + kWallNames[w] + " wall (or lies beyond it)");
    }
  }
  Particles before = particles_;
  const std::uint32_t id = particles_.add(spec, config_.thickness);
  const StepChoice choice = timeStep();
  if (dt_ > choice.limit) {
    particles_ = std::move(before);
    std::ostringstream why;
    why << "would need a step of at most " << choice.limit << " s (set by the "
        << choice.limiting_pair << "); the world steps dt = " << dt_ << " s";
    refuse(why.str());
  }
  const std::uint32_t k = id;  // appended: its index is its id
  index_of_id_.push_back(k);
  min_radius_ = std::min(min_radius_, spec.radius);
  if (p.inv_mass[k] == 0.0 || p.rotation[k] == RotationMode::kDriven) constrained_.push_back(k);
  neighbours_.start(particles_, config_.walls, config_.body_law, config_.wall_law, config_.neighbours);
  // Its energy enters the balance as it enters the world (it touches nothing yet).
  const double inertia = 0.5 * p.mass[k] * p.radius[k] * p.radius[k];
  reference_energy_ += 0.5 * p.mass[k] * (p.vx[k] * p.vx[k] + p.vy[k] * p.vy[k]) +
                       0.5 * inertia * p.omega[k] * p.omega[k] -
                       p.gravity_scale[k] * p.mass[k] *
                           (config_.gravity.x() * p.x[k] + config_.gravity.y() * p.y[k]);
  return id;
}

void World::setVelocity(std::uint32_t id, double vx, double vy) {
  if (id >= index_of_id_.size()) throw InputError("setVelocity: no body with id " + std::to_string(id));
  if (!std::isfinite(vx) || !std::isfinite(vy)) throw InputError("setVelocity: the velocity must be finite");
  settle();
  const std::uint32_t k = index_of_id_.at(id);
  particles_.vx[k] = vx;  // vx_pred stays the latest forces' (the next predict writes it)
  particles_.vy[k] = vy;
}

StepChoice World::timeStep() const {
  const Particles& p = particles_;
  // The lightest mobile bodies make the fastest contacts.
  double m1 = std::numeric_limits<double>::infinity(), m2 = m1;
  double r1 = 0.0, r2 = 0.0;  // their radii [m] (the Hertz law's R*)
  bool any_fixed = false;
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (p.inv_mass[k] == 0.0) {
      any_fixed = true;
      continue;
    }
    const double m = p.mass[k];
    if (m < m1) {
      m2 = m1;
      r2 = r1;
      m1 = m;
      r1 = p.radius[k];
    } else if (m < m2) {
      m2 = m;
      r2 = p.radius[k];
    }
  }
  StepChoice choice;
  choice.contact_time = std::numeric_limits<double>::infinity();
  choice.limit = std::numeric_limits<double>::infinity();
  // The Hertz contact time depends on the speed: taken at the fastest impact expected.
  auto consider = [&](const ContactLaw& law, double effective_mass, double effective_radius, const char* what) {
    const double e_star = 0.75 * law.hertz_modulus;
    const PairTimescale t =
        law.hertz ? hertzPairTimescale({effective_mass, effective_radius, e_star, law.mindlin / (2.0 * e_star),
                                        law.alpha, config_.impact_speed})
                  : pairTimescale(law, effective_mass);
    choice.contact_time = std::min(choice.contact_time, t.contact_time);
    if (t.critical_dt < choice.limit) {
      choice.limit = t.critical_dt;
      choice.limiting_pair = what;
    }
  };
  // On a fixed body or a wall R* is taken as the body's R, the shortest contact it can have.
  if (std::isfinite(m2)) consider(config_.body_law, m1 * m2 / (m1 + m2), r1 * r2 / (r1 + r2), "lightest body pair");
  if (std::isfinite(m1) && any_fixed) consider(config_.body_law, m1, r1, "lightest body on a fixed body");
  if (std::isfinite(m1) && config_.walls.any()) consider(config_.wall_law, m1, r1, "lightest body on a wall");
  if (!std::isfinite(choice.contact_time)) {
    // Nothing can collide: any step integrates free flight exactly.
    choice.contact_time = 0.0;
    choice.limit = std::numeric_limits<double>::infinity();
    choice.dt = config_.dt > 0.0 ? config_.dt : 1e-4;
    return choice;
  }
  choice.dt = config_.dt > 0.0 ? config_.dt : config_.dt_fraction * choice.contact_time;
  return choice;
}

void World::start() {
  if (started_) throw std::logic_error("World::start called twice");
  const StepChoice choice = timeStep();
  if (config_.dt > 0.0 && config_.dt > choice.limit) {
    std::ostringstream msg;
    msg << "time.dt = " << config_.dt << " s is above the stability limit " << choice.limit
        << " s (set by the " << choice.limiting_pair << "; contact time t_c = "
        << choice.contact_time << " s): use dt <= " << choice.limit
        << " s, or dt: auto (dt_fraction * t_c)";
    throw InputError(msg.str());
  }
  if (!config_.allow_unstable_dt && config_.dt <= 0.0 && choice.dt > choice.limit) {
    std::ostringstream msg;
    msg << "time.dt_fraction = " << config_.dt_fraction << " gives dt = " << choice.dt
        << " s, above the stability limit " << choice.limit << " s (set by the "
        << choice.limiting_pair << "; t_c = " << choice.contact_time
        << " s): use dt_fraction <= " << choice.limit / choice.contact_time;
    throw InputError(msg.str());
  }
  dt_ = choice.dt;
  sortSpatially();
  const Particles& p = particles_;
  min_radius_ = p.size() > 0 ? *std::min_element(p.radius.begin(), p.radius.end()) : 0.0;
  for (std::uint32_t k = 0; k < p.size(); ++k) {
    if (p.inv_mass[k] == 0.0 || p.rotation[k] == RotationMode::kDriven) constrained_.push_back(k);
  }
  torques_ = config_.body_law.frictional() || config_.wall_law.frictional();
  neighbours_.setThreads(config_.threads);
  neighbours_.start(particles_, config_.walls, config_.body_law, config_.wall_law,
                    config_.neighbours);
  started_ = true;
  computeForces(false);
  forces_after_drift_ = false;
  resetEnergyAccounts();
}

void World::sortSpatially() {
  // Neighbours in space become neighbours in memory: bodies ordered by strips one grain
  // wide (two median radii), then along the strip. With bodies in creation order (a random
  // deposition), every pair of the force loop is a cache miss once the bodies outgrow the
  // cache. The strips run across the bed's shorter side: a pair then reaches the fewest
  // bodies down the list, and the bodies that two threads' ranges share at their border
  // (the strip after the border) are the fewest. A bed wider than deep is ordered column by
  // column, bottom to top: at 64k grains (640 wide, 100 deep) the shared band is about 200
  // bodies, not the 700 of a row. Strips two grains wide would make the band twice as wide;
  // strips of one radius are slightly slower.
  Particles& p = particles_;
  const std::size_t n = p.size();
  if (n < 2) return;
  std::vector<double> radii(p.radius.begin(), p.radius.end());
  std::nth_element(radii.begin(), radii.begin() + static_cast<long>(n / 2), radii.end());
  const double strip_width = 2.0 * radii[n / 2];
  const auto [x_low, x_high] = std::minmax_element(p.x.begin(), p.x.end());
  const auto [y_low, y_high] = std::minmax_element(p.y.begin(), p.y.end());
  const bool columns = *x_high - *x_low > *y_high - *y_low;
  const AlignedVector<double>& across = columns ? p.x : p.y;  // which strip
  const AlignedVector<double>& along = columns ? p.y : p.x;   // where in it
  const double start = columns ? *x_low : *y_low;
  std::vector<std::uint32_t> order(n);
  for (std::uint32_t k = 0; k < n; ++k) order[k] = k;
  auto strip = [&](std::uint32_t k) { return std::floor((across[k] - start) / strip_width); };
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    const double sa = strip(a), sb = strip(b);
    return sa < sb || (sa == sb && along[a] < along[b]);
  });
  p.permute(order);
  for (std::uint32_t k = 0; k < n; ++k) index_of_id_[p.id[k]] = k;
}

void World::computeForces(bool drifted) {
  ForceStats stats;
  addSmallBodyForces(drifted, stats);
  addLargeBodyForces(stats);
  finishForceStatistics(stats);
}

void World::addSmallBodyForces(bool drifted, ForceStats& stats) {
  // Stages pair forces and wall forces: each body gets its body pairs' forces, then its
  // walls'. The team's worker of a range of bodies adds their wall pairs too, whose state it
  // just moved, once their body pairs are in, so that the bodies along the bed's sides and
  // floor have their sums taken to no other core. The walls' statistics come in
  // finishForceStatistics, in list order.
  Particles& p = particles_;
  PairList& wall_pairs = neighbours_.smallWallPairs();
  wall_results_.resize(wall_pairs.size());
  threaded_pairs_.setForces(p, neighbours_.bodyPairs(), config_.body_law, dt_, stats,
                            neighbours_.stats().smallGeneration(), config_.threads, drifted,
                            [&](std::size_t first, std::size_t end) {
                              addWallForcesOfBodies(p, wall_pairs, config_.walls, config_.wall_law, dt_, first,
                                                    end, wall_results_);
                            });
  addWallStats(wall_pairs, config_.wall_law, wall_results_, stats);
  pair_threads_ = threaded_pairs_.threadsRan();
}

void World::addLargeBodyForces(ForceStats& stats) {
  // Stage large bodies: their few pairs, on the calling thread, after every small body's
  // (the large bodies' walls last), the statistics in that order too.
  Particles& p = particles_;
  addPairForces(p, neighbours_.largePairs(), config_.body_law, dt_, stats);
  addWallForces(p, neighbours_.largeWallPairs(), config_.walls, config_.wall_law, dt_, stats, large_wall_results_);
}

void World::finishForceStatistics(const ForceStats& stats) {
  const Particles& p = particles_;
  last_stats_ = stats;
  max_overlap_seen_ = std::max(max_overlap_seen_, stats.max_overlap_ratio);
  // A fixed or driven body is held by a constraint that does the opposite of the contact
  // work on it: W = -(F.v + tau omega) dt.
  last_external_work_ = 0.0;
  for (std::uint32_t k : constrained_) {
    const double f_work = p.inv_mass[k] == 0.0 ? p.sums[k].fx * p.vx[k] + p.sums[k].fy * p.vy[k] : 0.0;
    last_external_work_ -= (f_work + p.sums[k].torque * p.omega[k]) * dt_;
  }
  checkOverlap();
}

void World::checkOverlap() const {
  const ForceStats& s = last_stats_;
  if (!(s.max_overlap_ratio > config_.max_overlap)) return;
  const Particles& p = particles_;
  std::ostringstream msg;
  msg << "at t = " << time_ << " s (step " << steps_ << ") the overlap between body "
      << p.id[s.worst_i];
  static const char* kWallNames[] = {"left", "right", "bottom", "top"};
  if (s.worst_j < 0) {
    msg << " and the " << kWallNames[-1 - s.worst_j] << " wall";
  } else {
    msg << " and body " << p.id[static_cast<std::size_t>(s.worst_j)];
  }
  // The overlap an impact reaches is set by the stiffness, not by the step: undamped, the
  // pair still closing at v_n peaks at delta_max = sqrt(delta^2 + m* v_n^2 / k_n), which
  // stays below f r for k_n' >= k_n (delta_max / (f r))^2. A shorter step helps only when
  // the step is unstable (above the limit).
  const std::uint32_t i = s.worst_i;
  const bool wall = s.worst_j < 0;
  const std::size_t j = wall ? i : static_cast<std::size_t>(s.worst_j);
  const ContactLaw& law = wall ? config_.wall_law : config_.body_law;
  const double r_small = wall ? p.radius[i] : std::min(p.radius[i], p.radius[j]);
  double inv_m = p.inv_mass[i], vn = 0.0;
  if (wall) {
    const auto [nx, ny] = Walls::normal(-1 - static_cast<int>(s.worst_j));
    vn = p.vx[i] * nx + p.vy[i] * ny;
  } else {
    inv_m += p.inv_mass[j];
    const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], d = std::hypot(dx, dy);
    if (d > 0) vn = ((p.vx[i] - p.vx[j]) * dx + (p.vy[i] - p.vy[j]) * dy) / d;
  }
  const double delta = s.max_overlap_ratio * r_small;
  const double closing = std::max(0.0, vn);
  const double peak = inv_m > 0 ? std::sqrt(delta * delta + closing * closing / (inv_m * law.kn)) : delta;
  const double target = config_.max_overlap * r_small;
  const StepChoice step = timeStep();
  msg << " is " << s.max_overlap_ratio << " of the smaller radius (" << delta << " m; limit "
      << config_.max_overlap << ", time.max_overlap), closing at " << closing
      << " m/s. The contact is too soft for this impact: contact.kn >= "
      << law.kn * (peak / target) * (peak / target)
      << " N/m at the very least (from this pair alone; bodies pushing behind it need more)";
  if (dt_ > step.limit) {
    msg << "; the step is also unstable: use dt <= " << step.limit << " s (now " << dt_ << " s)";
  } else {
    msg << "; the step dt = " << dt_ << " s is within its stability limit " << step.limit
        << " s, so a shorter one will not help";
  }
  throw NumericalFailure(msg.str());
}

EnergyReport World::energy() const {
  settle();
  const Particles& p = particles_;
  EnergyReport e;
  const double gx = config_.gravity.x(), gy = config_.gravity.y();
  for (std::size_t k = 0; k < p.size(); ++k) {
    e.kinetic += 0.5 * p.mass[k] * (p.vx[k] * p.vx[k] + p.vy[k] * p.vy[k]);
    const double inertia = 0.5 * p.mass[k] * p.radius[k] * p.radius[k];
    e.rotational += 0.5 * inertia * p.omega[k] * p.omega[k];
    e.gravitational -= p.gravity_scale[k] * p.mass[k] * (gx * p.x[k] + gy * p.y[k]);
  }
  if (started_) {
    e.elastic = pairElasticEnergy(p, neighbours_.bodyPairs(), config_.body_law) +
                pairElasticEnergy(p, neighbours_.largePairs(), config_.body_law) +
                wallElasticEnergy(p, neighbours_.smallWallPairs(), config_.walls, config_.wall_law) +
                wallElasticEnergy(p, neighbours_.largeWallPairs(), config_.walls, config_.wall_law);
  }
  // The losses found at the latest force evaluation belong to the step ahead of it (all of
  // it in symplectic Euler, the second half-kick's half in velocity Verlet): booking them
  // now would put the balance off by O(dt) in the middle of a contact.
  const double ahead = config_.integrator == Integrator::kVelocityVerlet ? 0.5 : 1.0;
  e.dissipated_normal = dissipated_normal_ - ahead * last_stats_.normal_dissipation;
  e.dissipated_friction = dissipated_friction_ - ahead * last_stats_.slip_dissipation;
  e.external_work = external_work_ - ahead * last_external_work_;
  e.residual = e.mechanical() - reference_energy_ + e.dissipated_normal + e.dissipated_friction -
               e.external_work;
  return e;
}

void World::scaleStiffness(double factor) {
  settle();  // the pending half-kick belongs to the old step
  for (ContactLaw* law : {&config_.body_law, &config_.wall_law}) {
    law->kn *= factor;
    law->kt *= factor;
    law->hertz_modulus *= factor;
    law->mindlin *= factor;
  }
  if (config_.dt > 0) {
    config_.dt /= std::sqrt(factor);
  }
  dt_ /= std::sqrt(factor);
  if (started_) {
    // Keep every tangential force k_t xi as it is: scaling k_t alone would load each
    // sticking contact by `factor` at once, and the packing would have to move to relax it.
    for (PairList* list : {&neighbours_.bodyPairs(), &neighbours_.largePairs(),
                           &neighbours_.smallWallPairs(), &neighbours_.largeWallPairs()}) {
      for (double& xi : list->xi) xi /= factor;
    }
    neighbours_.start(particles_, config_.walls, config_.body_law, config_.wall_law,
                      config_.neighbours);
    // The forces at time() with the dashpots at the settled velocity v(t).
    particles_.vx_pred = particles_.vx;
    particles_.vy_pred = particles_.vy;
    computeForces(false);
    forces_after_drift_ = false;
    resetEnergyAccounts();
  }
}

void World::resetEnergyAccounts() {
  // What the latest force evaluation found is booked for the step ahead (see energy()).
  const double ahead = config_.integrator == Integrator::kVelocityVerlet ? 0.5 : 1.0;
  dissipated_normal_ = ahead * last_stats_.normal_dissipation;
  dissipated_friction_ = ahead * last_stats_.slip_dissipation;
  external_work_ = ahead * last_external_work_;
  reference_energy_ = energy().mechanical();
}

}  // namespace crater
