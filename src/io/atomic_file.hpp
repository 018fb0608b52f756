// Outputs are complete or absent: each is written beside its final name and renamed into
// place once whole (rename is atomic within a file system), after an fsync so that a
// crash cannot leave a renamed but empty file.
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>

namespace crater {

/// Writes `bytes` to `path` atomically. Throws std::runtime_error naming the file (and the
/// reason, e.g. "No space left on device"); the old file, if any, is then left untouched.
void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes);

/// A file streamed while a run goes (CSV tables): written to PATH.part, moved to PATH by
/// commit(). Destroyed without commit(), the .part file stays for inspection and PATH
/// holds nothing half-written.
class StreamedFile {
 public:
  explicit StreamedFile(std::filesystem::path path);
  /// Continues a file a checkpoint saw `keep_bytes` long: PATH.part starts again from the
  /// first keep_bytes of PATH.part (a killed run) or, failing that, of PATH (an interrupted
  /// one, whose tables were moved into place). Throws InputError if neither holds them.
  StreamedFile(std::filesystem::path path, std::uint64_t keep_bytes);
  ~StreamedFile();
  StreamedFile(const StreamedFile&) = delete;
  StreamedFile& operator=(const StreamedFile&) = delete;

  void write(std::string_view text);
  /// Flushes what was written so far to the .part file (survives a later crash).
  void flush();
  /// Flushes and fsyncs: what was written survives a crash of the machine too.
  void sync();
  /// Flushes, fsyncs, closes and renames into place.
  void commit();
  const std::filesystem::path& path() const { return path_; }
  /// Bytes written so far, flushed or not.
  std::uint64_t size() const { return written_; }

 private:
  std::filesystem::path path_, part_;
  std::FILE* file_ = nullptr;
  std::uint64_t written_ = 0;
};

}  // namespace crater
