// The loops that turn candidate pairs into forces and torques: body-body pairs (eq. 1-3 of
// the seed) and body-wall pairs (the same law against a body of infinite mass).
#pragma once

#include <cstdint>
#include <vector>

#include "core/contact_law.hpp"
#include "core/pair_list.hpp"
#include "core/particles.hpp"
#include "core/walls.hpp"

namespace crater {

/// What one force evaluation learned besides the forces.
struct ForceStats {
  double normal_dissipation = 0.0;    ///< dashpot work this step [J]
  double slip_dissipation = 0.0;      ///< slider work this step [J]
  double max_overlap_ratio = 0.0;     ///< max delta / min(r_i, r_j) [-]
  std::uint32_t worst_i = 0;          ///< the pair that has it (index; j >= size(): wall)
  std::int64_t worst_j = -1;
  std::int64_t contacts = 0;          ///< touching pairs

  void note(double ratio, std::uint32_t i, std::int64_t j) {
    if (ratio > max_overlap_ratio) {
      max_overlap_ratio = ratio;
      worst_i = i;
      worst_j = j;
    }
  }
};

/// Adds the forces of every touching pair of `pairs` to p.sums; erases the history of pairs
/// that are apart.
void addPairForces(Particles& p, PairList& pairs, const ContactLaw& law, double dt, ForceStats& stats);

/// What one body-wall pair adds to its body and to the statistics (addWallForces holds one
/// a pair between its two halves).
struct WallPairResult {
  enum Kind : std::uint8_t { kNone, kEdge, kContact };
  double fx = 0.0, fy = 0.0, torque = 0.0;  ///< [N], [N m]
  double normal = 0.0;                      ///< |F_n| [N]
  double normal_dissipation = 0.0, slip_dissipation = 0.0;  ///< [J]
  double overlap_ratio = 0.0;               ///< delta / r
  Kind kind = kNone;  ///< nothing; the contact edge's spring alone (fx, fy); a contact
};

/// The same for body-wall pairs (pairs.j is the wall side); wall index reported as -1 - w.
/// Each pair's force is evaluated from its body's state, then all are added in list order.
/// The step does this for the small bodies on its team instead (addWallForcesOfBodies), each
/// worker the pairs of its own bodies within the pair-forces stage: a team of their own
/// would cost a wake-up, a join and the reads of bodies another worker has just moved, more
/// than the wall pairs themselves take. `results` keeps the per-pair results between calls.
void addWallForces(Particles& p, PairList& pairs, const Walls& walls, const ContactLaw& law,
                   double dt, ForceStats& stats, std::vector<WallPairResult>& results);

/// addWallForces in two halves, for a caller that runs the pairs on threads of its own (the
/// threaded pair forces, each thread on the wall pairs of its own bodies). First, for the
/// pairs whose body lies in [first_body, end_body), their forces into `results` (sized to
/// the list) and onto their bodies, in list order; a body's additions are its own, so the
/// thread that owns it adds them, and no other core's cache gives its sums back. Then, once
/// every pair's is in `results`, what addWallForces adds to `stats`, in list order: the
/// same bits.
void addWallForcesOfBodies(Particles& p, PairList& pairs, const Walls& walls, const ContactLaw& law,
                           double dt, std::size_t first_body, std::size_t end_body,
                           std::vector<WallPairResult>& results);
void addWallStats(const PairList& pairs, const ContactLaw& law, const std::vector<WallPairResult>& results,
                  ForceStats& stats);

/// Elastic energy stored in the touching pairs of a list [J].
double pairElasticEnergy(const Particles& p, const PairList& pairs, const ContactLaw& law);
double wallElasticEnergy(const Particles& p, const PairList& pairs, const Walls& walls,
                         const ContactLaw& law);

}  // namespace crater
