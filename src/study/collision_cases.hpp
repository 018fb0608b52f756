// Single collisions with closed forms (core/restitution_model.hpp), integrated at a given
// step: a head-on impact on a wall (restitution, overlap duration) and an oblique impact
// in gross sliding (rebound angle, spin). The errors of the convergence study.
//
// Measurement is exact in free flight (no gravity): the contact begins at t_on = gap / v
// and the body leaves the wall at t_sep = t - (y - R) / v_y, read from any later state,
// so the only error measured is the integrator's.
#pragma once

#include <cstdint>

#include "core/contact_law.hpp"
#include "core/world.hpp"

namespace crater {

struct CollisionSetup {
  ContactLaw law;             ///< the wall law (the body hits a wall: m* = m)
  double radius = 0.75e-3;    ///< [m]
  double density = 2500.0;    ///< [kg/m^3]
  double thickness = 1.5e-3;  ///< [m]
  double speed = 1.0;         ///< normal impact speed [m/s]
  Integrator integrator = Integrator::kVelocityVerlet;
  double dt_fraction = 0.02;  ///< dt / t_c
  /// Onset phases sampled: the gap before contact is v dt (2 + (k + 1/2) / phases), so the
  /// contact starts at evenly spread points inside a step.
  int phases = 8;
};

/// Errors of one kind over the onset phases: root mean square and the largest magnitude,
/// both of the relative error (measured - exact) / exact, and the mean (signed).
struct ErrorStat {
  double rms = 0.0;
  double max_abs = 0.0;
  double mean = 0.0;
};

struct CollisionErrors {
  ErrorStat restitution;      ///< head-on: e_measured / e - 1
  ErrorStat overlap_time;     ///< head-on: time the body overlaps the wall
  ErrorStat rebound_angle;    ///< oblique: angle of the rebound from the normal
  ErrorStat spin;             ///< oblique: omega after the impact
  double dt = 0.0;            ///< [s]
  double contact_time = 0.0;  ///< t_c [s]
  std::int64_t steps = 0;     ///< all phases, both impacts
  double wall_s = 0.0;        ///< wall time of all of them [s]
};

/// tan(theta) of the oblique impact: in gross sliding (> 3 mu J_el) and with the tangential
/// spring on its Coulomb cap from the first instant (k_t v_t > mu k_n v_n), so the closed
/// form Delta v_t = -mu J_el v_n, Delta omega = 2 Delta v_t / R holds exactly.
double obliqueTangent(const ContactLaw& law);

CollisionErrors measureCollisions(const CollisionSetup& setup);

}  // namespace crater
