#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "core/errors.hpp"

namespace crater {
namespace {

[[noreturn]] void fail(const std::string& what, const std::filesystem::path& path) {
  throw std::runtime_error("cannot " + what + " " + path.string() + ": " + std::strerror(errno));
}

std::filesystem::path temporaryBeside(const std::filesystem::path& path) {
  return path.string() + ".tmp-" + std::to_string(::getpid());
}

}  // namespace

void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  const std::filesystem::path tmp = temporaryBeside(path);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail("create", tmp);
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int saved = errno;
      ::close(fd);
      ::unlink(tmp.c_str());
      errno = saved;
      fail("write", path);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const int saved = errno;
    ::unlink(tmp.c_str());
    errno = saved;
    fail("write", path);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int saved = errno;
    ::unlink(tmp.c_str());
    errno = saved;
    fail("rename into", path);
  }
}

StreamedFile::StreamedFile(std::filesystem::path path)
    : path_(std::move(path)), part_(path_.string() + ".part") {
  if (path_.has_parent_path()) std::filesystem::create_directories(path_.parent_path());
  file_ = std::fopen(part_.c_str(), "wb");
  if (!file_) fail("create", part_);
}

StreamedFile::StreamedFile(std::filesystem::path path, std::uint64_t keep_bytes)
    : path_(std::move(path)), part_(path_.string() + ".part") {
  std::string kept;
  for (const std::filesystem::path& source : {part_, path_}) {
    std::FILE* in = std::fopen(source.c_str(), "rb");
    if (!in) continue;
    kept.resize(keep_bytes);
    const std::size_t got = std::fread(kept.data(), 1, keep_bytes, in);
    std::fclose(in);
    if (got == keep_bytes) break;
    kept.clear();
  }
  if (kept.size() != keep_bytes) {
    throw InputError("cannot resume " + path_.string() + ": neither it nor its .part file holds the " +
                     std::to_string(keep_bytes) + " bytes the checkpoint recorded");
  }
  file_ = std::fopen(part_.c_str(), "wb");
  if (!file_) fail("create", part_);
  write(kept);
}

StreamedFile::~StreamedFile() {
  if (file_) std::fclose(file_);
}

void StreamedFile::write(std::string_view text) {
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size()) fail("write", part_);
  written_ += text.size();
}

void StreamedFile::flush() {
  if (std::fflush(file_) != 0) fail("write", part_);
}

void StreamedFile::sync() {
  flush();
  if (::fsync(::fileno(file_)) != 0) fail("write", part_);
}

void StreamedFile::commit() {
  if (!file_) return;
  flush();
  if (::fsync(::fileno(file_)) != 0) fail("write", part_);
  const int closed = std::fclose(file_);
  file_ = nullptr;
  if (closed != 0) fail("write", part_);
  if (std::rename(part_.c_str(), path_.c_str()) != 0) fail("rename into", path_);
}

}  // namespace crater
