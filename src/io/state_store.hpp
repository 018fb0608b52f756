// states/: the stored snapshots of a run, one file per output time, for `crater render`
// and `crater view`. Binary, little-endian, versioned, with a checksum; written
// atomically (temp file, then rename).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/snapshot.hpp"

namespace crater {

/// states/state_00042.bin for index 42.
std::filesystem::path statePath(const std::filesystem::path& run_dir, int index);

/// Writes one snapshot atomically. Throws std::runtime_error on an I/O failure.
void writeState(const std::filesystem::path& path, const Snapshot& snapshot);

/// Reads one snapshot. Throws InputError on a missing, corrupt, truncated or
/// wrong-version file, naming the file.
Snapshot readState(const std::filesystem::path& path);

/// The stored state files of a run folder, in time order.
std::vector<std::filesystem::path> listStates(const std::filesystem::path& run_dir);

}  // namespace crater
