#include "study/collision_cases.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/errors.hpp"
#include "core/restitution_model.hpp"
#include "core/time_step.hpp"

namespace crater {
namespace {

struct Impact {
  double restitution = 0.0;   // v_y after / v_n
  double overlap_time = 0.0;  // [s]
  double vx = 0.0, vy = 0.0;  // after [m/s]
  double omega = 0.0;         // after [rad/s]
  std::int64_t steps = 0;
};

// One disk at height R + gap moving at (vx, -v) onto the floor, stepped until it has left.
Impact impact(const CollisionSetup& s, const ContactLaw& law, double vx, double gap) {
  WorldConfig config;
  config.thickness = s.thickness;
  config.gravity = Vec2(0.0, 0.0);
  config.body_law = law;
  config.wall_law = law;
  config.integrator = s.integrator;
  config.dt_fraction = s.dt_fraction;
  config.walls.width = 1.0e3;
  config.walls.height = 1.0;
  config.walls.present = {false, false, true, false};
  config.allow_unstable_dt = true;  // a ladder may start above the limit of an overdamped law
  World world(config);
  const double r = s.radius;
  world.add({.x = 0.5 * config.walls.width, .y = r + gap, .vx = vx, .vy = -s.speed, .radius = r,
             .density = s.density});
  world.start();
  const Particles& p = world.particles();
  const double t_on = gap / s.speed;
  // Generous bound: the flight to the wall plus a hundred contact times.
  const std::int64_t max_steps = static_cast<std::int64_t>(gap / s.speed / world.dt()) +
                                 static_cast<std::int64_t>(100.0 / s.dt_fraction) + 10;
  bool touched = false;
  std::int64_t k = 0;
  for (; k < max_steps; ++k) {
    world.step();
    if (p.y[0] < r) touched = true;
    if (touched && p.y[0] > r && p.vy[0] > 0.0) break;
  }
  if (k == max_steps) throw NumericalFailure("convergence study: the test disk never left the wall");
  // A force sample acts over two half-kicks of velocity Verlet: the exit correction found
  // on the first step apart is only half applied when that step ends. Fly on a little.
  for (int extra = 0; extra < 3; ++extra) world.step();
  Impact out;
  out.vx = p.vx[0];
  out.vy = p.vy[0];
  out.omega = p.omega[0];
  out.restitution = p.vy[0] / s.speed;
  const double t_sep = world.time() - (p.y[0] - r) / p.vy[0];
  out.overlap_time = t_sep - t_on;
  out.steps = world.steps();
  return out;
}

class Accumulator {
 public:
  void add(double relative_error) {
    sum_sq_ += relative_error * relative_error;
    sum_ += relative_error;
    max_ = std::max(max_, std::abs(relative_error));
    ++n_;
  }
  ErrorStat stat() const {
    return {n_ ? std::sqrt(sum_sq_ / n_) : 0.0, max_, n_ ? sum_ / n_ : 0.0};
  }

 private:
  double sum_sq_ = 0, sum_ = 0, max_ = 0;
  int n_ = 0;
};

ContactLaw obliqueLaw(const ContactLaw& law) {
  ContactLaw l = law;
  l.cap = FrictionCap::kElastic;  // the closed form with J_el (PHYSICS-NOTES.md)
  if (!(l.mu > 0.0)) l.mu = 0.5;
  return l;
}

}  // namespace

double obliqueTangent(const ContactLaw& law) {
  const ContactLaw l = obliqueLaw(law);
  const ClippedCollision c = clippedCollision(l.zeta);
  // Twice each bound, so the slip never stops and the spring is capped from the start.
  return std::max({2.0, 6.0 * l.mu * c.elastic_impulse, 2.0 * l.mu * l.kn / l.kt});
}

CollisionErrors measureCollisions(const CollisionSetup& s) {
  const auto start = std::chrono::steady_clock::now();
  const double mass = s.density * std::numbers::pi * s.radius * s.radius * s.thickness;
  const PairTimescale ts = pairTimescale(s.law, mass);
  const ClippedCollision exact = clippedCollision(s.law.zeta);
  const double dt = s.dt_fraction * ts.contact_time;
  const double e = exact.restitution;
  const double overlap_time = exact.overlap_duration / ts.omega0;

  const ContactLaw oblique = obliqueLaw(s.law);
  const ClippedCollision exact_oblique = clippedCollision(oblique.zeta);
  const double tan_theta = obliqueTangent(s.law);
  const double v = s.speed;
  const double dvt = -oblique.mu * exact_oblique.elastic_impulse * v;
  const double angle = std::atan2(tan_theta * v + dvt, exact_oblique.restitution * v);
  const double omega = 2.0 * dvt / s.radius;

  Accumulator rest, overlap, rebound, spin;
  CollisionErrors out;
  for (int k = 0; k < s.phases; ++k) {
    const double gap = v * dt * (2.0 + (k + 0.5) / s.phases);
    const Impact head_on = impact(s, s.law, 0.0, gap);
    rest.add(head_on.restitution / e - 1.0);
    overlap.add(head_on.overlap_time / overlap_time - 1.0);
    const Impact slide = impact(s, oblique, tan_theta * v, gap);
    rebound.add(std::atan2(slide.vx, slide.vy) / angle - 1.0);
    spin.add(slide.omega / omega - 1.0);
    out.steps += head_on.steps + slide.steps;
  }
  out.restitution = rest.stat();
  out.overlap_time = overlap.stat();
  out.rebound_angle = rebound.stat();
  out.spin = spin.stat();
  out.dt = dt;
  out.contact_time = ts.contact_time;
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace crater
