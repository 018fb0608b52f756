// The contacts of a packing of disks in a box, and its rattlers.
//
// Two disks touch when their gap |c_i - c_j| - (r_i + r_j) is at most kContactTolerance *
// (r_i + r_j): overlapping pairs (a settled bed's contacts overlap by about 1e-9 m) and pairs
// that touch exactly up to rounding (a hand-built lattice) both count. A disk touches a
// wall the same way, with r_i in place of r_i + r_j.
//
// Rattlers are the disks that carry no load in the network: with fewer than two contacts
// (grains or walls). They are removed one at a time, each removal taking its contact from
// the disk it touched, until every remaining disk has at least two contacts among the
// remaining disks and walls.
#pragma once

#include <cstdint>
#include <vector>

#include "analysis/disk_set.hpp"

namespace crater {

/// Relative contact tolerance on the gap [-]: 1e-9 of the sum of radii (1.5e-12 m for
/// 1.5 mm grains), above rounding, far below a settled bed's overlaps.
inline constexpr double kContactTolerance = 1e-9;

/// The walls of the box: x = 0, x = width, y = 0, where present.
struct BoxWalls {
  double width = 0.0;  ///< [m]
  bool left = false, right = false, bottom = false;
};

struct ContactNetwork {
  std::vector<std::vector<std::uint32_t>> contacts;  ///< per disk, the disks it touches
  std::vector<int> wall_contacts;                     ///< per disk, the walls it touches
  std::vector<char> rattler;                          ///< per disk, removed as a rattler
  /// Per disk, its contacts with non-rattlers and walls (0 for a rattler).
  std::vector<int> load_bearing_contacts;
};

/// The contacts and rattlers of `disks` in `walls`.
ContactNetwork contactNetwork(const DiskSet& disks, const BoxWalls& walls);

}  // namespace crater
