// A bed's settling checkpoint (settle_checkpoint.hpp): a preparation interrupted in any
// stage (soft compaction, stiffening ramp, last rest, the rest after levelling), at its
// first or last block, leaves a checkpoint and no bed in the cache, and the next
// preparation continues it to the very bed, bit for bit, that an uninterrupted one gives,
// and removes the checkpoint. The file refuses another bed's key and names itself when
// corrupt.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "bed/bed_levelling.hpp"
#include "bed/bed_preparation.hpp"
#include "bed/pile_settler.hpp"
#include "bed/settle_checkpoint.hpp"
#include "core/errors.hpp"
#include "run/material_laws.hpp"
#include "run/world_setup.hpp"
#include "scene/scene_reader.hpp"
#include "support/test_support.hpp"

namespace crater {
namespace {

// 400 grains of 1.5 mm in a 45 mm box: some 14 rows, a bed of a second.
const std::string kScene =
    "name: settle-checkpoint\n"
    "domain: {width: 0.045, height: 0.1}\n"
    "bed: {count: 400, seed: 7, size: {kind: uniform, min: 1.35e-3, max: 1.65e-3}}\n"
    "time: {end: 0.01}\n";

struct Bed {
  SceneDef scene;
  WorldConfig config;
};

Bed bedOf(const std::vector<std::string>& overrides = {}) {
  Bed out{parseScene(kScene, "settle.yaml", overrides), {}};
  out.config = bedConfigFor(out.scene, worldConfigFor(out.scene));
  return out;
}

PreparedBed prepare(const Bed& bed, const std::filesystem::path& cache, const SettleProgress& progress = {}) {
  return prepareBed(bed.scene.bed, bed.config, bed.scene.domain.width, cache, progress);
}

/// The files of `cache` whose name ends in `extension`.
std::vector<std::filesystem::path> filesEndingIn(const std::filesystem::path& cache, const std::string& extension) {
  std::vector<std::filesystem::path> found;
  for (const auto& entry : std::filesystem::directory_iterator(cache)) {
    if (entry.path().extension() == extension) found.push_back(entry.path());
  }
  return found;
}

/// Prepares `bed` in `cache`, interrupted at its `stop`-th progress report (counting from 1).
void prepareInterruptedAt(const Bed& bed, const std::filesystem::path& cache, std::int64_t stop) {
  std::int64_t reports = 0;
  const SettleProgress interrupt = [&](double, double) {
    if (++reports == stop) throw Interrupted("test interrupt");
  };
  EXPECT_THROW(prepare(bed, cache, interrupt), Interrupted);
  EXPECT_EQ(reports, stop);
}

void expectSameGrains(const PreparedBed& a, const PreparedBed& b) {
  ASSERT_EQ(a.grains.size(), b.grains.size());
  // BedGrain is six doubles: equal bytes are equal bits.
  EXPECT_EQ(std::memcmp(a.grains.data(), b.grains.data(), a.grains.size() * sizeof(BedGrain)), 0);
  EXPECT_EQ(a.settle_steps, b.settle_steps);
  EXPECT_EQ(a.soft_steps, b.soft_steps);
  EXPECT_EQ(a.ramp_steps, b.ramp_steps);
  EXPECT_EQ(a.settle_time, b.settle_time);
  EXPECT_EQ(a.kinetic_ratio, b.kinetic_ratio);
  EXPECT_EQ(a.softening, b.softening);
}

/// Interrupts the preparation of `bed` at report `stop` in a fresh cache (seeded with the
/// files of `seed_cache` ending in .bin, if given), then prepares it again: the bed
/// `reference` is expected, and the checkpoint gone.
void expectResumedToGive(const Bed& bed, std::int64_t stop, const PreparedBed& reference,
                         const std::filesystem::path& seed_cache = {}) {
  SCOPED_TRACE("interrupted at report " + std::to_string(stop));
  const std::filesystem::path cache = test::freshDirectory("settle-checkpoint-resumed");
  if (!seed_cache.empty()) {
    for (const auto& file : filesEndingIn(seed_cache, ".bin")) {
      std::filesystem::copy_file(file, cache / file.filename());
    }
  }
  const auto beds_before = filesEndingIn(cache, ".bin").size();
  prepareInterruptedAt(bed, cache, stop);
  EXPECT_EQ(filesEndingIn(cache, ".settling").size(), 1u);
  EXPECT_EQ(filesEndingIn(cache, ".bin").size(), beds_before);
  const PreparedBed resumed = prepare(bed, cache);
  expectSameGrains(resumed, reference);
  EXPECT_FALSE(resumed.from_cache);
  EXPECT_TRUE(filesEndingIn(cache, ".settling").empty());
}

TEST(SettleCheckpoint, ABedInterruptedInEachStageResumesToTheSameBed) {
  const Bed bed = bedOf();
  const PreparedBed reference = prepare(bed, test::freshDirectory("settle-checkpoint-reference"));
  const std::int64_t soft = reference.soft_steps / kCheckEvery;
  const std::int64_t ramp = reference.ramp_steps / kCheckEvery;
  const std::int64_t all = reference.settle_steps / kCheckEvery;
  ASSERT_GT(soft, 4);
  ASSERT_GT(ramp, 4);
  ASSERT_GT(all - soft - ramp, 4);
  // The soft stage's first, middle and last block (the last one calm: the resumed stage
  // must end without stepping), the ramp's middle, the last rest's first and last block.
  for (std::int64_t stop : {std::int64_t{1}, soft / 2, soft, soft + ramp / 2, soft + ramp + 1, all}) {
    expectResumedToGive(bed, stop, reference);
  }
}

TEST(SettleCheckpoint, ALevelledBedInterruptedInItsRestResumesToTheSameBed) {
  const Bed poured = bedOf();
  const std::filesystem::path reference_cache = test::freshDirectory("settle-checkpoint-level");
  const PreparedBed deposited = prepare(poured, reference_cache);
  const double level = lowestColumnTop(deposited.grains, poured.scene.domain.width) - 0.5e-3;
  const Bed levelled = bedOf({"bed.level=" + std::to_string(level)});
  const PreparedBed reference = prepare(levelled, reference_cache);
  const std::int64_t rest = (reference.settle_steps - deposited.settle_steps) / kCheckEvery;
  ASSERT_GT(rest, 4);
  // The poured bed is in the cache: every report is the levelled rest's.
  std::filesystem::remove(reference.cache_file);
  for (std::int64_t stop : {std::int64_t{2}, rest}) {
    expectResumedToGive(levelled, stop, reference, reference_cache);
  }
}

TEST(SettleCheckpoint, AnotherBedsCheckpointIsNotContinued) {
  const std::filesystem::path cache = test::freshDirectory("settle-checkpoint-key");
  prepareInterruptedAt(bedOf(), cache, 3);
  const auto files = filesEndingIn(cache, ".settling");
  ASSERT_EQ(files.size(), 1u);
  const Bed bed = bedOf();
  const std::string key = bedCacheKey(bed.scene.bed, bed.config, bed.scene.domain.width);
  const auto own = readSettleCheckpoint(files[0], key);
  ASSERT_TRUE(own.has_value());
  EXPECT_EQ(own->stage, SettleStage::kSoft);
  EXPECT_EQ(own->world.steps, 3 * kCheckEvery);
  EXPECT_GT(own->wall_before_s, 0.0);
  EXPECT_FALSE(readSettleCheckpoint(files[0], key + " seed 8").has_value());
  EXPECT_FALSE(readSettleCheckpoint(cache / "absent.settling", key).has_value());
}

TEST(SettleCheckpoint, ACorruptCheckpointIsNamedWithWhatToDo) {
  const std::filesystem::path cache = test::freshDirectory("settle-checkpoint-corrupt");
  prepareInterruptedAt(bedOf(), cache, 2);
  const auto file = filesEndingIn(cache, ".settling").at(0);
  {
    std::fstream bytes(file, std::ios::in | std::ios::out | std::ios::binary);
    bytes.seekp(100);
    bytes.put('\x5a');
  }
  const Bed bed = bedOf();
  try {
    prepare(bed, cache);
    FAIL() << "a corrupt checkpoint was read";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(file.string()), std::string::npos) << message;
    EXPECT_NE(message.find("delete it to prepare the bed from its deposit again"), std::string::npos)
        << message;
  }
}

TEST(SettleCheckpoint, SettingsRoundTripThroughTheConfig) {
  WorldConfig config = bedOf().config;
  WorldConfig changed = config;
  changed.body_law.kn *= 3;
  changed.wall_law.mindlin = 5;
  changed.dt = 1e-7;
  changed.background_damping = 1000;
  applySettings(settingsOf(changed), config);
  EXPECT_EQ(settingsOf(config), settingsOf(changed));
  EXPECT_EQ(config.body_law.kn, changed.body_law.kn);
  EXPECT_EQ(config.background_damping, 1000);
}

}  // namespace
}  // namespace crater
