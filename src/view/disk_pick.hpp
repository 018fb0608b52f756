// Which disk a click hit, on the stored state, and what the page shows of it.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "core/snapshot.hpp"

namespace crater {

struct DiskInfo {
  std::size_t index = 0;         ///< into the snapshot's arrays
  std::uint32_t id = 0;          ///< stable body id
  std::string kind;              ///< grain | projectile | body
  double x = 0, y = 0;           ///< centre [m]
  double radius = 0;             ///< [m]
  double vx = 0, vy = 0;         ///< [m/s]
  double omega = 0;              ///< [rad/s], counter-clockwise
  int contacts = 0;              ///< touching bodies and walls
  double force = 0;              ///< sum of |F_n| over its contacts [N]
  double max_contact_force = 0;  ///< its largest |F_n| [N]
};

/// The disk whose area holds (x, y) [m]; where disks overlap, the one whose centre is
/// nearest. nullopt when the point lies on no disk. Brute force over the bodies: a click
/// costs a pass over 16k disks, well under a millisecond.
std::optional<DiskInfo> pickDisk(const Snapshot& snapshot, double x, double y);

/// The body with that stable id, so the page can follow a picked disk through time.
std::optional<DiskInfo> findDisk(const Snapshot& snapshot, std::uint32_t id);

/// What the page shows of body `index` of the snapshot.
DiskInfo diskInfo(const Snapshot& snapshot, std::size_t index);

}  // namespace crater
