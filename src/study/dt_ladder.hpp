// The time-step ladder of the convergence study and the observed order of convergence.
//
// A scheme of order p has error E(dt) ~ C dt^p, so between two steps the observed order is
// p = ln(E1 / E2) / ln(dt1 / dt2); over a ladder it is the least-squares slope of ln E
// against ln dt.
#pragma once

#include <string>
#include <vector>

#include "core/world.hpp"
#include "scene/scene_choices.hpp"

namespace crater {

/// dt / t_c of the ladder: t_c/10, t_c/20, t_c/50, t_c/100, t_c/200, t_c/400.
std::vector<double> defaultDtLadder();

/// The integrators the core offers, with their scene names.
struct IntegratorChoice {
  Integrator integrator;
  IntegratorKind kind;  ///< time.integrator
  std::string name;     ///< its scene-file name: nameOf(kind)
};
std::vector<IntegratorChoice> allIntegrators();

/// Least-squares slope of ln(error) against ln(dt) over the points whose error is above
/// `floor` (round-off); NaN with fewer than two such points.
double observedOrder(const std::vector<double>& dt, const std::vector<double>& error,
                     double floor = 1e-13);

/// ln(e1 / e2) / ln(dt1 / dt2); NaN where either error is at or below `floor`.
double pairOrder(double dt1, double e1, double dt2, double e2, double floor = 1e-13);

}  // namespace crater
