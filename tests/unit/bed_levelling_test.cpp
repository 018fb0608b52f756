// Levelling a prepared bed (bed.level, bed_levelling.hpp): the grains whose centre lies
// above the plane leave, the rest settle again, the surface is flat where it was poured
// wavy; a plane above the lowest column top is refused; the scene key reads, writes back
// and refuses what it cannot mean; and the lowest column top on a hand-built pile.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "analysis/free_surface.hpp"
#include "bed/bed_levelling.hpp"
#include "bed/bed_preparation.hpp"
#include "core/errors.hpp"
#include "run/material_laws.hpp"
#include "run/world_setup.hpp"
#include "scene/scene_reader.hpp"
#include "support/test_support.hpp"

namespace crater {
namespace {

// 1,500 grains of 1.5 mm in an 80 mm box: 20 rows, a surface that varies by a few mm.
const std::string kScene =
    "name: level\n"
    "domain: {width: 0.08, height: 0.2}\n"
    "bed: {count: 1500, seed: 3, size: {kind: uniform, min: 1.35e-3, max: 1.65e-3}}\n"
    "time: {end: 0.01}\n";

struct Prepared {
  SceneDef scene;
  PreparedBed bed;
};

/// The bed of kScene with `overrides`, cached in one folder for the whole program, so that
/// the poured bed is prepared once and the levelled ones start from it.
Prepared prepared(const std::vector<std::string>& overrides = {}) {
  static const std::filesystem::path cache = test::freshDirectory("bed-levelling");
  Prepared out{parseScene(kScene, "level.yaml", overrides), {}};
  out.bed = prepareBed(out.scene.bed, bedConfigFor(out.scene, worldConfigFor(out.scene)),
                       out.scene.domain.width, cache);
  return out;
}

std::string levelAt(double level) {
  char text[48];
  std::snprintf(text, sizeof text, "bed.level=%.17g", level);
  return text;
}

double roughness(const std::vector<BedGrain>& grains, double width) {
  std::vector<double> x, y, r;
  for (const BedGrain& g : grains) {
    x.push_back(g.x);
    y.push_back(g.y);
    r.push_back(g.radius);
  }
  return surfaceRoughness(x, y, r, 0.5 * width, 0.5 * width - 1.5e-3);
}

std::string levelError(const PreparedBed& base, const SceneDef& scene, double level) {
  PreparedBed bed = base;
  BedDef def = scene.bed;
  def.level = level;
  try {
    levelBed(bed, def, bedConfigFor(scene, worldConfigFor(scene)), scene.domain.width, {});
  } catch (const InputError& e) {
    return e.what();
  }
  return "<no error>";
}

TEST(BedLevelling, RemovesTheGrainsAboveThePlaneAndFlattensTheSurface) {
  const Prepared poured = prepared();
  const double width = poured.scene.domain.width;
  const double level = lowestColumnTop(poured.bed.grains, width) - 0.5e-3;
  const auto below = std::count_if(poured.bed.grains.begin(), poured.bed.grains.end(),
                                   [&](const BedGrain& g) { return g.y <= level; });
  ASSERT_LT(below, static_cast<long>(poured.bed.grains.size()) - 20) << "the plane must cut the surface";

  const Prepared levelled = prepared({levelAt(level)});
  EXPECT_EQ(static_cast<long>(levelled.bed.grains.size()), below);
  // Settling again moves the grains down, never up past the plane by more than its overlaps.
  double highest = 0.0;
  for (const BedGrain& g : levelled.bed.grains) highest = std::max(highest, g.y);
  EXPECT_LE(highest, level + 1e-6);
  // Every column reaches within a grain of the plane, and the surface is flat.
  EXPECT_GT(lowestColumnTop(levelled.bed.grains, width), level - 1.65e-3);
  EXPECT_LT(roughness(levelled.bed.grains, width), 0.5 * roughness(poured.bed.grains, width));
  EXPECT_LT(levelled.bed.surface_height, poured.bed.surface_height);
  // The rest is counted on top of the preparation, and reaches the settling threshold.
  EXPECT_GT(levelled.bed.settle_steps, poured.bed.settle_steps);
  EXPECT_LT(levelled.bed.kinetic_ratio, levelled.scene.bed.settle_energy);
  EXPECT_FALSE(levelled.bed.from_cache);
  // Levelled, it is cached under its own key: the second time it is read, the same grains.
  const Prepared again = prepared({levelAt(level)});
  EXPECT_TRUE(again.bed.from_cache);
  EXPECT_NE(again.bed.cache_file, poured.bed.cache_file);
  ASSERT_EQ(again.bed.grains.size(), levelled.bed.grains.size());
  EXPECT_EQ(again.bed.grains.back().y, levelled.bed.grains.back().y);
}

TEST(BedLevelling, RefusesAPlaneAboveTheLowestColumnTop) {
  const Prepared poured = prepared();
  const double lowest = lowestColumnTop(poured.bed.grains, poured.scene.domain.width);
  const std::string error = levelError(poured.bed, poured.scene, lowest + 1e-4);
  EXPECT_NE(error.find("bed.level = "), std::string::npos) << error;
  EXPECT_NE(error.find("set bed.level to at most"), std::string::npos) << error;
  EXPECT_EQ(levelError(poured.bed, poured.scene, lowest), "<no error>");
  EXPECT_NE(levelError(poured.bed, poured.scene, 1e-4).find("removes every grain"), std::string::npos);
}

TEST(BedLevelling, LowestColumnTopOfAHandBuiltPile) {
  // Three 2 mm columns over [2, 8] mm of a 10 mm box (mean d = 2 mm): tops 4, 3 and 5 mm;
  // the grains in the wall strips [0, 2) and (8, 10] mm are left out.
  const std::vector<BedGrain> pile = {
      {3e-3, 3e-3, 1e-3}, {5e-3, 2e-3, 1e-3}, {7e-3, 4e-3, 1e-3}, {1e-3, 1e-3, 1e-3}, {9e-3, 1e-3, 1e-3}};
  EXPECT_NEAR(lowestColumnTop(pile, 10e-3), 3e-3, 1e-15);
  EXPECT_TRUE(std::isnan(lowestColumnTop({}, 10e-3)));
}

TEST(BedLevelling, SceneKeyReadsWritesBackAndRefusesWhatItCannotMean) {
  const SceneDef s = parseScene(kScene, "level.yaml", {"bed.level=0.025"});
  EXPECT_EQ(s.bed.level, 0.025);
  EXPECT_EQ(parseScene(writeScene(s), "level.yaml"), s);
  EXPECT_EQ(writeScene(parseScene(kScene, "level.yaml")).find("level:"), std::string::npos);
  // An unlevelled bed keeps the cache key it had before the key existed.
  const SceneDef poured = parseScene(kScene, "level.yaml");
  EXPECT_EQ(bedCacheKey(poured.bed, worldConfigFor(poured), 0.08).find("level"), std::string::npos);
  auto error = [](const std::vector<std::string>& overrides) {
    try {
      parseScene(kScene, "level.yaml", overrides);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("<no error>");
  };
  EXPECT_NE(error({"bed.level=-0.01"}).find("bed.level: must be >= 0"), std::string::npos);
  EXPECT_NE(error({"bed.level=0.02", "bed.file=p.csv"}).find("applies only to a deposited bed"),
            std::string::npos);
}

}  // namespace
}  // namespace crater
