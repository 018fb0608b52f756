// The on-disk form of a prepared bed: magic, version, checksum, the key it was made
// for, the grains and the preparation figures. Written atomically.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "bed/bed_preparation.hpp"

namespace crater {

void saveBed(const std::filesystem::path& path, const std::string& key, const PreparedBed& bed);

/// The bed stored at `path` for `key`; nullopt when the file is absent or was made for
/// another key. Throws InputError for a corrupt, truncated or wrong-version file.
std::optional<PreparedBed> loadBed(const std::filesystem::path& path, const std::string& key);

}  // namespace crater
