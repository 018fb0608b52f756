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
