// The linear spring-dashpot contact with its normal force clipped at zero (never
// attractive), solved exactly for one collision in dimensionless form.
//
// With omega_0 = sqrt(k/m*) and zeta = gamma / (2 sqrt(m* k)), the overlap x (in units of
// v0/omega_0) obeys x'' = -x - 2 zeta x' from x(0) = 0, x'(0) = 1, and the contact ends when
// the force x + 2 zeta x' reaches zero (before x does, when zeta > 0). Clipping makes the
// rebound stronger than the textbook e = exp(-pi zeta / sqrt(1 - zeta^2)), so the dashpot
// must be set from this model for the user to get the restitution they asked for.
#pragma once

namespace crater {

struct ClippedCollision {
  double restitution = 1.0;       ///< e = exit speed / entry speed [-]
  double duration = 0.0;          ///< contact time * omega_0 [-]
  /// integral of k x dt while the bodies overlap, / (m* v0) [-]. The overlap outlasts the
  /// force: after the clip the bodies part freely at speed e, and x falls from x(t_c) to
  /// zero, so an elastic-force friction cap (seed eq. 3) keeps acting meanwhile.
  double elastic_impulse = 0.0;
  double overlap_duration = 0.0;  ///< time the bodies overlap * omega_0 [-]
  double total_impulse = 0.0;     ///< (1 + e) [-]
};

/// The exact single collision for damping ratio zeta >= 0.
ClippedCollision clippedCollision(double zeta);

/// The damping ratio zeta that gives restitution e in (0, 1] with the clipped force
/// (zeta = 0 for e = 1). Bisection on the monotone e(zeta), to 1e-13 relative.
double dampingRatioForRestitution(double restitution);

/// The textbook, unclipped relation, for comparison: zeta = -ln e / sqrt(pi^2 + ln^2 e).
double unclippedDampingRatio(double restitution);

}  // namespace crater
