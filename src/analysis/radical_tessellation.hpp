// The radical-plane (power, Laguerre) tessellation of a set of disks: each disk's cell is
// the set of points whose power |p - c_i|^2 - r_i^2 is least for that disk. Its dual is the
// regular triangulation of the centres weighted by r_i^2 (CGAL's Regular_triangulation_2);
// for equal radii it is the Voronoi tessellation and its dual the Delaunay triangulation.
// Disks that do not overlap each lie inside their own cell, so none is hidden.
#pragma once

#include <cstdint>
#include <vector>

#include "analysis/disk_set.hpp"

namespace crater {

/// One neighbour of a disk's cell: the disk it shares a cell edge with and that edge's length.
struct CellNeighbour {
  std::uint32_t index = 0;
  double edge_length = 0.0;  ///< [m]; 0 for a degenerate edge (four co-circular centres)
};

struct RadicalTessellation {
  /// Per disk, the neighbours across the finite edges of its cell (unordered).
  std::vector<std::vector<CellNeighbour>> neighbours;
  /// Per disk, true when its cell is bounded: not on the convex hull, not hidden.
  std::vector<char> bounded;
};

/// The tessellation of `disks`. Fewer than three disks, or all on one line, give cells that
/// are all unbounded.
RadicalTessellation radicalTessellation(const DiskSet& disks);

}  // namespace crater
