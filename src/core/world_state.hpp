// Everything a started World holds that the next step depends on, as plain data: what a
// checkpoint stores so that a resumed run continues bit for bit. The laws, walls and
// settings are not here; they come from the scene, which the checkpoint names.
#pragma once

#include <cstdint>
#include <vector>

#include "core/force_loop.hpp"
#include "core/neighbour_search.hpp"
#include "core/particles.hpp"

namespace crater {

/// The neighbour lists as built, their reference positions and their contact history. The
/// cell grid is not here: every list build bins the bodies afresh.
struct NeighbourState {
  double skin = 0.0, large_skin = 0.0, cell_size = 0.0;  ///< [m]
  std::vector<std::uint32_t> small, large;
  std::vector<char> is_large;
  PairList small_pairs, large_pairs, small_walls, large_walls;
  std::vector<double> small_ref_x, small_ref_y, large_ref_x, large_ref_y;  ///< [m]
  double small_drift_at_large_build = 0.0;  ///< [m]
  double carried_drift = 0.0;               ///< [m], NeighbourSearch::carriedDrift
  NeighbourStats stats;
};

struct WorldState {
  Particles particles;                      ///< in their present (sorted) order
  std::vector<std::uint32_t> index_of_id;
  std::vector<std::uint32_t> constrained;
  double dt = 0.0, min_radius = 0.0, time = 0.0;  ///< [s], [m], [s]
  std::int64_t steps = 0;
  ForceStats last_stats;
  double max_overlap_seen = 0.0;
  double dissipated_normal = 0.0, dissipated_friction = 0.0;  ///< [J]
  double external_work = 0.0, last_external_work = 0.0;       ///< [J]
  double reference_energy = 0.0;                              ///< [J]
  NeighbourState neighbours;
};

}  // namespace crater
