// The frame every binary file of Crater has (stored states, bed cache, and later
// checkpoints): 8 bytes of magic, a format version, an FNV-1a checksum and the size of the
// payload. A file is written atomically and read back whole, so a truncated, corrupt or
// foreign file is always recognised, and named in the error.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace crater {

struct FileFormat {
  const char* magic;       ///< exactly 8 characters
  unsigned version;
  const char* what;        ///< "stored state", "bed file": for messages
  const char* advice;      ///< appended to every error (may be empty)
};

/// Frames the payload and writes it atomically (writeFileAtomically).
void writeFramedFile(const std::filesystem::path& path, const FileFormat& format,
                     std::string_view payload);

/// The payload of a framed file; nullopt if the file does not exist. Throws InputError
/// for a file that is not of this format, another version, truncated or corrupt.
std::optional<std::string> readFramedFile(const std::filesystem::path& path, const FileFormat& format);

}  // namespace crater
