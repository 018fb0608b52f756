#include "bed/bed_cache.hpp"


#include "core/errors.hpp"
#include "io/framed_file.hpp"
#include "io/binary_codec.hpp"

namespace crater {
namespace {

const FileFormat kBedFormat{"CRBED001", 3, "bed file",
                            " (delete it to prepare the bed again, or set bed.cache: false)"};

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
  writeFramedFile(path, kBedFormat, w.bytes());
}

std::optional<PreparedBed> loadBed(const std::filesystem::path& path, const std::string& key) {
  const std::optional<std::string> payload = readFramedFile(path, kBedFormat);
  if (!payload) return std::nullopt;
  BinaryReader r(*payload);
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
    throw InputError(path.string() + ": bed file is truncated" + kBedFormat.advice);
  }
}

}  // namespace crater
