#include "io/framed_file.hpp"

#include <cstring>
#include <fstream>
#include <sstream>

#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/binary_codec.hpp"

namespace crater {
namespace {
constexpr std::size_t kMagicSize = 8;
constexpr std::size_t kHeadSize = kMagicSize + 4 + 8 + 8;  // magic, version, checksum, size
}  // namespace

void writeFramedFile(const std::filesystem::path& path, const FileFormat& format,
                     std::string_view payload) {
  BinaryWriter head;
  head.put<std::uint32_t>(format.version);
  head.put(fnv1a(payload));
  head.put<std::uint64_t>(payload.size());
  std::string file(format.magic, kMagicSize);
  file += head.bytes();
  file += payload;
  writeFileAtomically(path, file);
}

std::optional<std::string> readFramedFile(const std::filesystem::path& path, const FileFormat& format) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string data = buffer.str();
  auto fail = [&](const std::string& why) {
    return InputError(path.string() + ": " + why + format.advice);
  };
  if (data.size() < kHeadSize || std::memcmp(data.data(), format.magic, kMagicSize) != 0) {
    throw fail(std::string("not a Crater ") + format.what);
  }
  BinaryReader h(std::string_view(data).substr(kMagicSize, kHeadSize - kMagicSize));
  const auto version = h.get<std::uint32_t>();
  const auto checksum = h.get<std::uint64_t>();
  const auto size = h.get<std::uint64_t>();
  if (version != format.version) {
    throw fail(std::string(format.what) + " version " + std::to_string(version) +
               ", this Crater reads version " + std::to_string(format.version));
  }
  std::string payload = data.substr(kHeadSize);
  if (payload.size() != size) throw fail(std::string(format.what) + " is truncated");
  if (fnv1a(payload) != checksum) throw fail(std::string(format.what) + " is corrupt (checksum)");
  return payload;
}

}  // namespace crater
