#include "bed/bed_cache.hpp"

#include <fstream>
#include <sstream>

#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/binary_codec.hpp"

namespace crater {
namespace {

constexpr char kMagic[8] = {'C', 'R', 'B', 'E', 'D', '0', '0', '1'};
constexpr std::uint32_t kVersion = 3;

}  // namespace

void saveBed(const std::filesystem::path& path, const std::string& key, const PreparedBed& bed) {
  BinaryWriter w;
  w.putString(key);
  w.put(bed.density);
  w.put(bed.packing_fraction);
  w.put(bed.surface_height);
  w.put(bed.settle_time);
  w.put(bed.settle_steps);
  w.put(bed.kinetic_ratio);
  w.put(bed.softening);
  w.put(bed.soft_steps);
  w.put(bed.ramp_steps);
  w.put(bed.preparation_wall_s);
  w.putArray(bed.grains);
  BinaryWriter head;
  head.put(kVersion);
  head.put(fnv1a(w.bytes()));
  head.put<std::uint64_t>(w.bytes().size());
  writeFileAtomically(path, std::string(kMagic, sizeof kMagic) + head.bytes() + w.bytes());
}

std::optional<PreparedBed> loadBed(const std::filesystem::path& path, const std::string& key) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string data = buffer.str();
  const std::string advice = " (delete it to prepare the bed again, or set bed.cache: false)";
  const std::size_t head = sizeof kMagic + 4 + 8 + 8;
  if (data.size() < head || data.compare(0, sizeof kMagic, kMagic, sizeof kMagic) != 0) {
    throw InputError(path.string() + ": not a Crater bed file" + advice);
  }
  BinaryReader h(std::string_view(data).substr(sizeof kMagic, head - sizeof kMagic));
  const auto version = h.get<std::uint32_t>();
  const auto checksum = h.get<std::uint64_t>();
  const auto size = h.get<std::uint64_t>();
  if (version != kVersion) {
    throw InputError(path.string() + ": bed file version " + std::to_string(version) +
                     ", this Crater reads version " + std::to_string(kVersion) + advice);
  }
  const std::string_view payload = std::string_view(data).substr(head);
  if (payload.size() != size) throw InputError(path.string() + ": bed file is truncated" + advice);
  if (fnv1a(payload) != checksum) throw InputError(path.string() + ": bed file is corrupt" + advice);
  BinaryReader r(payload);
  try {
    if (r.getString(1 << 20) != key) return std::nullopt;
    PreparedBed bed;
    bed.density = r.get<double>();
    bed.packing_fraction = r.get<double>();
    bed.surface_height = r.get<double>();
    bed.settle_time = r.get<double>();
    bed.settle_steps = r.get<std::int64_t>();
    bed.kinetic_ratio = r.get<double>();
    bed.softening = r.get<double>();
    bed.soft_steps = r.get<std::int64_t>();
    bed.ramp_steps = r.get<std::int64_t>();
    bed.preparation_wall_s = r.get<double>();
    bed.grains = r.getArray<BedGrain>(1ull << 32);
    bed.from_cache = true;
    bed.cache_file = path.string();
    return bed;
  } catch (const std::out_of_range&) {
    throw InputError(path.string() + ": bed file is truncated" + advice);
  }
}

}  // namespace crater
