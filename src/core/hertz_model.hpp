// The Hertzian contact (`contact.model: hertz`): the sphere law applied to the disks, its
// elastic constants, the closed forms of an undamped head-on collision, and one damped,
// clipped collision solved in dimensionless form, from which the damping that gives a
// restitution e is found (as restitution_model.hpp does for the linear law).
//
// Normal:   F_n = K delta^(3/2) + gamma(delta) v_n, clipped at 0 (never attractive),
//           K = (4/3) E* sqrt(R*) [N/m^(3/2)], gamma(delta) = alpha sqrt(m* K) delta^(1/4)
//           (Tsuji 1992: the dashpot grows with the contact radius, so e does not depend on
//           the impact speed), alpha from hertzDampingForRestitution(e).
// Tangent stiffness of the normal spring: k_n(delta) = dF/ddelta = 2 E* sqrt(R* delta).
// Mindlin: k_t(delta) = 8 G* sqrt(R* delta); for one material k_t / k_n = 2 (1 - nu) / (2 - nu).
// The sphere law on disks is a convention (a true 2D line contact is nearly linear): the
// masses scale with the thickness, the force does not, so results depend on the thickness.
#pragma once

namespace crater {

/// E* = 1 / ((1 - nu_i^2) / E_i + (1 - nu_j^2) / E_j) [Pa].
double hertzEffectiveModulus(double youngs_i, double poisson_i, double youngs_j, double poisson_j);

/// G* = 1 / ((2 - nu_i) / G_i + (2 - nu_j) / G_j), G = E / (2 (1 + nu)) [Pa].
double mindlinEffectiveShear(double youngs_i, double poisson_i, double youngs_j, double poisson_j);

/// k_t / k_n at the same overlap, 8 G* / (2 E*) = 4 G* / E* [-] (one material: 2 (1-nu)/(2-nu)).
double mindlinStiffnessRatio(double effective_modulus, double effective_shear);

/// K = (4/3) E* sqrt(R*), so that F_n = K delta^(3/2) [N/m^(3/2)].
double hertzCoefficient(double effective_modulus, double effective_radius);

/// The undamped head-on collision at relative speed v [m/s] of a pair of effective mass m*
/// [kg]: energy m* v^2 / 2 = (2/5) K delta_max^(5/2) gives
/// delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5) [m].
double hertzMaxOverlap(double effective_mass, double effective_radius, double effective_modulus,
                       double speed);

/// t_c / (delta_max / v) = 2 integral_0^1 dx / sqrt(1 - x^(5/2)) = (4/5) B(2/5, 1/2)
/// = 2.94325... (Johnson, Contact Mechanics, ch. 11, writes 2.94).
double hertzContactTimeFactor();

/// The undamped contact time t_c = 2.94325 delta_max / v
/// = 2.86825 (m*^2 / (R* E*^2 v))^(1/5) [s] (2.86825 = 2.94325 (15/16)^(2/5)).
double hertzContactTime(double effective_mass, double effective_radius, double effective_modulus,
                        double speed);

/// One damped Hertz collision in the units of hertzTimeUnit and hertzLengthUnit: the overlap x
/// obeys x'' = -x^(3/2) - alpha x^(1/4) x' from x(0) = 0, x'(0) = 1, and the contact ends
/// when the force x^(3/2) + alpha x^(1/4) x' reaches zero (before x does, when alpha > 0).
struct HertzCollision {
  double restitution = 1.0;    ///< exit speed / entry speed [-]
  double duration = 0.0;       ///< contact time / T [-]
  double max_overlap = 0.0;    ///< delta_max / (v T) [-]
};

/// T = (m* / K)^(2/5) v^(-1/5) [s], the time unit of HertzCollision.
double hertzTimeUnit(double effective_mass, double hertz_coefficient, double speed);

/// The clipped collision for alpha >= 0, integrated by RK4 in s = t^(1/4), in which the
/// overlap (a series in powers of t^(1/4)) is smooth, its end located by bisection.
HertzCollision clippedHertzCollision(double alpha);

/// The alpha that gives restitution e in (0, 1] with the clipped law (0 for e = 1):
/// regula falsi on the monotone e(alpha), to 1e-12 relative.
double hertzDampingForRestitution(double restitution);

/// The local damping ratio gamma / (2 sqrt(m* k_n(delta))) of the Tsuji dashpot against the
/// tangent stiffness, alpha / sqrt(6), the same at every overlap [-].
double hertzDampingRatio(double alpha);

}  // namespace crater
