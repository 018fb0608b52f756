// ParaView / OVITO export: one VTK XML PolyData file (.vtp) per snapshot, the bodies as
// points (vertex cells) with their data, and a .pvd collection that lists them in time.
// No GL: plain text files, written atomically (temp file, then rename).
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "core/snapshot.hpp"

namespace crater {

/// Writes the snapshot's bodies as points (x, y, 0) [m] with point data: radius [m],
/// velocity [m/s] (3 components, z = 0), omega [rad/s], angle [rad], contact_force [N] (sum
/// of normal force magnitudes), kind (0 grain, 1 projectile, 2 body) and id. In ParaView,
/// draw them with the Glyph filter (sphere, scale by radius, scale factor 2 for diameter).
/// Throws std::runtime_error naming the file on an I/O failure.
void writeVtp(const std::filesystem::path& path, const Snapshot& snapshot);

/// One entry of a .pvd collection: the time [s] and the .vtp file, relative to the .pvd.
struct PvdEntry {
  double time = 0.0;
  std::string file;
};

/// Writes the .pvd collection that ParaView opens as a time series.
void writePvd(const std::filesystem::path& path, const std::vector<PvdEntry>& entries);

/// Writes dir/<stem>_00000.vtp ... for each snapshot and dir/<stem>.pvd; returns the .pvd.
std::filesystem::path exportVtkSeries(const std::vector<Snapshot>& snapshots,
                                      const std::filesystem::path& dir,
                                      const std::string& stem = "bodies");

}  // namespace crater
