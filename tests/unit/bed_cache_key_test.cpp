// The bed cache key (bedCacheKey, bed_preparation.hpp): a prepared bed is reused for any run
// with the same key, so every scene value that shapes the bed must change the key (else a
// run would get a bed made under another law, gravity, box or step), and values that do not
// shape it must leave the key alone (else runs that differ only in the projectile would
// settle the same bed again). Each row is a --set on a small scene, keyed as the program
// keys it: bedCacheKey(scene.bed, worldConfigFor(scene), scene.domain.width).
#include <gtest/gtest.h>

#include <cctype>
#include <ostream>
#include <string>
#include <vector>

#include "bed/bed_preparation.hpp"
#include "run/world_setup.hpp"
#include "scene/scene_reader.hpp"

namespace crater {
namespace {

// A truncated-normal bed, so that mean, sigma, min and max all shape it, with a projectile
// and outputs whose values must not matter.
const std::string kBase =
    "name: bed-key\n"
    "domain: {width: 0.05, height: 0.1}\n"
    "bed: {count: 200, seed: 4, size: {kind: normal, mean: 1.5e-3, sigma: 0.2e-3, min: 1.0e-3, "
    "max: 2.0e-3}}\n"
    "projectile: {diameter: 6.0e-3, velocity: [0, -20]}\n"
    "time: {end: 0.01}\n"
    "output: {interval: 2.0e-4}\n";

std::string keyOf(const std::vector<std::string>& overrides) {
  const SceneDef scene = parseScene(kBase, "bed-key.yaml", overrides);
  return bedCacheKey(scene.bed, worldConfigFor(scene), scene.domain.width);
}

struct KeyCase {
  const char* label;
  std::vector<std::string> base;  ///< --set options of both scenes
  std::vector<std::string> change;  ///< --set options of the second one only
  bool shapes_the_bed;
};
void PrintTo(const KeyCase& c, std::ostream* os) { *os << c.label; }

const std::vector<KeyCase> kCases = {
    // The contact law of the grains, and of the walls they settle against.
    {"contact.kn", {}, {"contact.kn=3e6"}, true},
    {"contact.kt_ratio", {}, {"contact.kt_ratio=0.3"}, true},
    {"contact.restitution", {}, {"contact.restitution=0.6"}, true},
    {"contact.friction", {}, {"contact.friction=0.3"}, true},
    {"contact.friction_cap", {}, {"contact.friction_cap=total"}, true},
    {"contact.onset_correction", {}, {"contact.onset_correction=false"}, true},
    {"walls.kn", {}, {"walls.kn=5e6"}, true},
    {"walls.friction", {}, {"walls.friction=0.2"}, true},
    {"walls.restitution", {}, {"walls.restitution=0.7"}, true},
    // The box, the walls, gravity and the disks' thickness (their mass).
    {"domain.width", {}, {"domain.width=0.06"}, true},
    {"walls.left", {}, {"walls.left=false"}, true},
    {"walls.right", {}, {"walls.right=false"}, true},
    {"walls.bottom", {}, {"walls.bottom=false"}, true},
    {"walls.top", {}, {"walls.top=true"}, true},
    {"gravity y", {}, {"gravity=[0, -5]"}, true},
    {"gravity x", {}, {"gravity=[0.5, -9.81]"}, true},
    {"thickness", {}, {"thickness=2e-3"}, true},
    // The step and the integrator of the settling.
    {"time.dt", {}, {"time.dt=2e-7"}, true},
    {"time.dt after an explicit one", {"time.dt=2e-7"}, {"time.dt=1e-7"}, true},
    {"time.dt_fraction", {}, {"time.dt_fraction=0.01"}, true},
    {"time.integrator", {}, {"time.integrator=symplectic_euler"}, true},
    // The grains.
    {"bed.size.kind", {}, {"bed.size.kind=uniform"}, true},
    {"bed.size.mean", {}, {"bed.size.mean=1.6e-3"}, true},
    {"bed.size.sigma", {}, {"bed.size.sigma=0.3e-3"}, true},
    {"bed.size.min", {}, {"bed.size.min=1.1e-3"}, true},
    {"bed.size.max", {}, {"bed.size.max=1.9e-3"}, true},
    {"bed.size.diameter", {"bed.size={kind: mono, diameter: 1.5e-3}"}, {"bed.size.diameter=1.4e-3"}, true},
    {"bed.size.diameters", {"bed.size={kind: discrete, diameters: [1e-3, 2e-3], fractions: [0.5, 0.5]}"},
     {"bed.size.diameters=[1e-3, 1.8e-3]"}, true},
    {"bed.size.fractions", {"bed.size={kind: discrete, diameters: [1e-3, 2e-3], fractions: [0.5, 0.5]}"},
     {"bed.size.fractions=[0.4, 0.6]"}, true},
    {"bed.density", {}, {"bed.density=2600"}, true},
    {"bed.count", {}, {"bed.count=201"}, true},
    {"bed.seed", {}, {"bed.seed=5"}, true},
    {"bed.level", {}, {"bed.level=0.01"}, true},
    {"bed.level after another", {"bed.level=0.01"}, {"bed.level=0.012"}, true},
    {"bed.settle_energy", {}, {"bed.settle_energy=1e-5"}, true},
    {"bed.settle_max_time", {}, {"bed.settle_max_time=0.2"}, true},
    // What happens after the bed is made, or only decides whether a run stops.
    {"projectile.velocity", {}, {"projectile.velocity=[3, -50]"}, false},
    {"projectile.diameter", {}, {"projectile.diameter=8e-3"}, false},
    {"projectile.density", {}, {"projectile.density=2500"}, false},
    {"projectile.omega", {}, {"projectile.omega=100"}, false},
    {"projectile.x", {}, {"projectile.x=0.02"}, false},
    {"time.end", {}, {"time.end=0.5"}, false},
    {"time.max_overlap", {}, {"time.max_overlap=0.4"}, false},
    {"output.interval", {}, {"output.interval=1e-3"}, false},
    {"output.frames", {}, {"output.frames.interval=1e-3"}, false},
    {"output.movie", {}, {"output.movie.fps=60"}, false},
    {"name", {}, {"name=another"}, false},
    {"bed.cache", {}, {"bed.cache=false"}, false},
};

class BedCacheKey : public ::testing::TestWithParam<KeyCase> {};

TEST_P(BedCacheKey, ChangesExactlyWithWhatShapesTheBed) {
  const KeyCase& c = GetParam();
  std::vector<std::string> changed = c.base;
  changed.insert(changed.end(), c.change.begin(), c.change.end());
  const std::string before = keyOf(c.base), after = keyOf(changed);
  if (c.shapes_the_bed) {
    EXPECT_NE(after, before) << c.label << " shapes the bed but leaves its key as it was";
  } else {
    EXPECT_EQ(after, before) << c.label << " does not shape the bed but changes its key";
  }
}

INSTANTIATE_TEST_SUITE_P(Fields, BedCacheKey, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<KeyCase>& row) {
                           std::string name;
                           for (const char ch : std::string(row.param.label)) {
                             name += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
                           }
                           return name;
                         });

// The same scene gives the same key, whatever else was read before.
TEST(BedCacheKeyOfAScene, IsAFunctionOfTheScene) {
  const std::string a = keyOf({});
  keyOf({"contact.kn=3e6"});
  EXPECT_EQ(keyOf({}), a);
  EXPECT_FALSE(a.empty());
}

}  // namespace
}  // namespace crater
