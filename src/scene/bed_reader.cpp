// Reading the `bed:` section: the size distribution (mono, uniform, normal, discrete) with
// the relations between its parameters, the deposition and settling keys, and a given bed's
// packing file. The section's keys are listed once here.
#include "scene/bed_reader.hpp"

#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "scene/enum_choice.hpp"
#include "scene/number_text.hpp"

namespace crater {

namespace {

const Keys kBedKeys{"size",        "density",       "count",           "seed",
                    "preparation", "settle_energy", "settle_max_time", "cache",
                    "file",        "format",        "overlap_tolerance", "relax",
                    "material",    "level"};
const Keys kSizeKeys{"kind", "diameter", "min", "max", "mean", "sigma", "diameters", "fractions"};
const Keys kPackingFormats{"csv", "lammps-data", "lammps-dump"};

constexpr std::int64_t kMaxGrains = 100000000;  // 1e8: beyond any run this code can do
constexpr double kFractionSumTolerance = 1.0e-6;

/// The relations between a distribution's parameters, for the kinds that use them.
void checkSize(const SizeDistributionDef& s, const MapReader& map) {
  const NodeRef& self = map.self();
  if (s.kind == SizeKind::kUniform || s.kind == SizeKind::kNormal) {
    if (!(s.min < s.max)) {
      const NodeRef at = map.get("max").value_or(map.get("min").value_or(self));
      at.failHere(self.key() + ".min must be < " + self.key() + ".max for kind " + std::string(nameOf(s.kind)) +
                  ", got min " + formatNumber(s.min) + " >= max " + formatNumber(s.max));
    }
  }
  if (s.kind == SizeKind::kNormal && (s.mean < s.min || s.mean > s.max)) {
    map.get("mean").value_or(self).failHere(self.key() + ".mean must be in [min, max] = [" +
                                            formatNumber(s.min) + ", " + formatNumber(s.max) +
                                            "], got " + formatNumber(s.mean));
  }
  if (s.kind != SizeKind::kDiscrete) return;
  const NodeRef diameters = map.get("diameters").value_or(self);
  if (s.diameters.empty()) {
    diameters.failHere(self.key() +
                       ".diameters: kind discrete needs a non-empty list of "
                       "diameters [m] and one number fraction per diameter");
  }
  const NodeRef fractions = map.get("fractions").value_or(self);
  if (s.fractions.size() != s.diameters.size()) {
    fractions.failHere(self.key() + ".fractions: must have one entry per diameter (" +
                       std::to_string(s.diameters.size()) + "), got " +
                       std::to_string(s.fractions.size()));
  }
  double sum = 0.0;
  for (const double f : s.fractions) sum += f;
  if (std::abs(sum - 1.0) > kFractionSumTolerance) {
    fractions.fail("must sum to 1 (within 1e-6), got a sum of " + formatNumber(sum));
  }
}

SizeDistributionDef readSize(const NodeRef& ref) {
  SizeDistributionDef s;
  const MapReader map(ref, kSizeKeys);
  enumChoice(map, "kind", s.kind);
  map.number("diameter", s.diameter, Bound::positive());
  map.number("min", s.min, Bound::positive());
  map.number("max", s.max, Bound::positive());
  map.number("mean", s.mean, Bound::positive());
  map.number("sigma", s.sigma, Bound::positive());
  if (const auto d = map.get("diameters")) s.diameters = readNumberList(*d, Bound::positive());
  if (const auto f = map.get("fractions")) s.fractions = readNumberList(*f, Bound::unitClosed());
  checkSize(s, map);
  return s;
}

}  // namespace

BedDef readBed(const NodeRef& ref, MaterialUse& use) {
  BedDef b;
  const MapReader map(ref, kBedKeys);
  b.present = true;
  use = readMaterialUse(map, b.material);
  if (const auto size = map.get("size")) b.size = readSize(*size);
  map.number("density", b.density, Bound::positive());
  map.integer("count", b.count, 1, kMaxGrains);
  if (const auto seed = map.get("seed")) b.seed = readUnsigned(*seed);
  enumChoice(map, "preparation", b.preparation);
  map.number("settle_energy", b.settle_energy, Bound::positive());
  map.number("settle_max_time", b.settle_max_time, Bound::positive());
  map.flag("cache", b.cache);
  map.number("level", b.level, Bound::nonNegative());
  if (const auto file = map.get("file")) {
    b.file = readText(*file);
    if (b.file.empty()) file->fail("must be the path of a packing file, got ''");
  }
  // The given bed's own keys mean nothing to a deposited bed: refused there rather than
  // ignored (and dropped when the scene is written back).
  for (const char* key : {"format", "overlap_tolerance", "relax"}) {
    if (b.file.empty() && map.has(key)) {
      map.get(key)->fail(std::string("applies only to a given bed; add bed.file or remove bed.") + key);
    }
  }
  if (!b.file.empty() && b.level > 0) {
    map.get("level")->fail("applies only to a deposited bed; a given bed (bed.file) is used as it "
                           "is: remove bed.level or bed.file");
  }
  map.choice("format", b.format, kPackingFormats);
  map.number("overlap_tolerance", b.overlap_tolerance, Bound::unitOpenClosed());
  map.number("relax", b.relax, Bound::nonNegative());
  return b;
}

}  // namespace crater
