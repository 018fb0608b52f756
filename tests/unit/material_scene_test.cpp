// Materials from the scene to the law (src/scene/material_reader.cpp,
// src/run/material_laws.cpp, src/core/material_table.hpp): the scene's materials written
// and read back exactly, the mixing rules and a contacts: entry per pair, the used
// materials and the bodies' indices, one material without a table and its values in the
// law, two with the table, the bed's law, and the densities a material gives.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/hertz_model.hpp"
#include "core/restitution_model.hpp"
#include "run/material_laws.hpp"
#include "run/world_setup.hpp"
#include "scene/scene_reader.hpp"

namespace crater {
namespace {

const std::string kTwo =
    "materials:\n"
    "  - {name: glass, density: 2500, restitution: 0.5, friction: 0.5}\n"
    "  - {name: steel, density: 7800, restitution: 0.9, friction: 0.2}\n";

const std::string kBodies =
    "bodies:\n"
    "  - {x: 0.01, y: 0.3, material: steel}\n"
    "  - {x: 0.02, y: 0.3, material: glass}\n"
    "  - {x: 0.03, y: 0.3}\n";

SceneDef sceneOf(const std::string& text) { return parseScene(text, "materials.yaml"); }

TEST(MaterialScene, WrittenAndReadBackExactly) {
  const SceneDef s = sceneOf("contact: {model: hertz}\n"
                             "materials:\n"
                             "  - {name: glass, density: 2500, youngs_modulus: 6.3e10, poisson: 0.24}\n"
                             "  - {name: steel-1.a, friction: 0.25, restitution: 0.8}\n"
                             "contacts: [{pair: [steel-1.a, glass], friction: 0.3}]\n"
                             "projectile: {material: steel-1.a}\n"
                             "bodies: [{x: 0, y: 0, material: glass}]\n");
  const std::string text = writeScene(s);
  const SceneDef back = parseScene(text, "materials.yaml");
  EXPECT_EQ(back, s) << text;
  ASSERT_EQ(back.materials.size(), 2u);
  EXPECT_FALSE(back.materials[1].density.has_value());
  EXPECT_EQ(back.contacts[0].pair[0], "steel-1.a");
  EXPECT_EQ(back.projectiles[0].material, "steel-1.a");
}

TEST(MaterialScene, AMaterialsDensityIsTheBodys) {
  const SceneDef s = sceneOf(kTwo + "domain: {}\nbed: {material: steel}\nprojectile: {material: glass}\n" + kBodies);
  EXPECT_EQ(s.bed.density, 7800.0);
  EXPECT_EQ(s.projectiles[0].density, 2500.0);
  EXPECT_EQ(s.bodies[0].density, 7800.0);
  EXPECT_EQ(s.bodies[2].density, 2500.0);  // no material: its own (the default)
}

TEST(MaterialScene, MixingRulesAndEntries) {
  const SceneDef s = sceneOf(kTwo + "contacts: [{pair: [glass, steel], friction: 0.35}]\n" + kBodies);
  const auto used = usedMaterials(s);
  ASSERT_EQ(used.size(), 3u);  // glass, steel and contact's own for the third body
  EXPECT_EQ(used[0].name, "glass");
  EXPECT_EQ(used[2].name, "contact");
  const PairValues gs = pairValues(s, used[0], used[1]);
  EXPECT_DOUBLE_EQ(gs.restitution, 0.7);  // (0.5 + 0.9) / 2: the entry gives none
  EXPECT_FALSE(gs.from_entry_restitution);
  EXPECT_DOUBLE_EQ(gs.friction, 0.35);
  EXPECT_TRUE(gs.from_entry_friction);
  const PairValues sc = pairValues(s, used[1], used[2]);  // steel against contact's 0.5, 0.5
  EXPECT_DOUBLE_EQ(sc.restitution, 0.7);
  EXPECT_DOUBLE_EQ(sc.friction, 0.2);
  const PairValues gg = pairValues(s, used[0], used[0]);
  EXPECT_DOUBLE_EQ(gg.restitution, 0.5);
  EXPECT_DOUBLE_EQ(gg.friction, 0.5);
  EXPECT_EQ(materialIndexOf(s, "steel"), 1);
  EXPECT_EQ(materialIndexOf(s, ""), 2);
}

TEST(MaterialScene, TwoMaterialsFillTheTable) {
  const SceneDef s = sceneOf(kTwo + "contacts: [{pair: [steel, glass], restitution: 0.6, friction: 0.3}]\n" +
                             "bodies:\n  - {x: 0, y: 0, material: steel}\n  - {x: 0.01, y: 0, material: glass}\n");
  const WorldConfig c = worldConfigFor(s);
  ASSERT_TRUE(c.body_law.materials);
  const MaterialTable& t = *c.body_law.materials;
  ASSERT_EQ(t.count, 2u);
  const std::size_t gs = t.pairIndex(0, 1), sg = t.pairIndex(1, 0), ss = t.pairIndex(1, 1);
  EXPECT_EQ(t.mu[gs], 0.3);
  EXPECT_EQ(t.mu[sg], 0.3);
  EXPECT_EQ(t.zeta[gs], dampingRatioForRestitution(0.6));
  EXPECT_EQ(t.dashpot_scale[gs], 2.0 * dampingRatioForRestitution(0.6));
  EXPECT_EQ(t.zeta[ss], dampingRatioForRestitution(0.9));
  // The law's scalars bound the pairs': the glass pair's zeta and mu are the largest.
  EXPECT_EQ(c.body_law.zeta, dampingRatioForRestitution(0.5));
  EXPECT_EQ(c.body_law.mu, 0.5);
  // The pair's dashpot: the unit one times its scale, 2 zeta sqrt(m* k_n).
  const double m = 1.5e-5;
  EXPECT_NEAR(c.body_law.dashpot(m) * t.dashpot_scale[gs], pairLaw(c.body_law, 0, 1).dashpot(m),
              1e-15 * pairLaw(c.body_law, 0, 1).dashpot(m));
  // Walls keep contact's values against every material.
  EXPECT_EQ(c.wall_law.mu, 0.5);
  EXPECT_FALSE(c.wall_law.materials);
  // The bed preparation of a glass bed takes the glass pair's law, without the table.
  SceneDef bedded = s;
  bedded.bed.material = "glass";
  const WorldConfig bed = bedConfigFor(bedded, c);
  EXPECT_FALSE(bed.body_law.materials);
  EXPECT_EQ(bed.body_law.mu, 0.5);
}

TEST(MaterialScene, HertzPairsTakeTheMixedModuli) {
  const SceneDef s = sceneOf("contact: {model: hertz, restitution: 0.5}\n"
                             "materials:\n"
                             "  - {name: glass, youngs_modulus: 6.3e10, poisson: 0.24}\n"
                             "  - {name: steel, youngs_modulus: 2.0e11, poisson: 0.3}\n"
                             "bodies:\n  - {x: 0, y: 0, vx: 1, material: steel}\n"
                             "  - {x: 0.01, y: 0, material: glass}\n");
  const WorldConfig c = worldConfigFor(s);
  ASSERT_TRUE(c.body_law.materials);
  const MaterialTable& t = *c.body_law.materials;
  const double e_star = 1.0 / ((1.0 - 0.24 * 0.24) / 6.3e10 + (1.0 - 0.3 * 0.3) / 2.0e11);
  EXPECT_NEAR(t.hertz_modulus[t.pairIndex(0, 1)], 4.0 / 3.0 * e_star, 1e-12 * e_star);
  EXPECT_NEAR(t.hertz_modulus[t.pairIndex(1, 1)], 4.0 / 3.0 * 2.0e11 / (2.0 * (1.0 - 0.09)), 1e-3);
  EXPECT_EQ(t.mindlin[t.pairIndex(0, 1)], 8.0 * mindlinEffectiveShear(6.3e10, 0.24, 2.0e11, 0.3));
  // The stiffest pair (steel-steel) sets the law's scalar modulus, so the time step.
  EXPECT_EQ(c.body_law.hertz_modulus, t.hertz_modulus[t.pairIndex(1, 1)]);
  EXPECT_EQ(t.dashpot_scale[0], t.alpha[0] * std::sqrt(t.hertz_modulus[0]));
}

TEST(MaterialScene, OneUsedMaterialPutsItsValuesInTheLawWithoutATable) {
  // Two materials listed, one used: no table; its values replace contact's in the law.
  const SceneDef s = sceneOf(kTwo + "bodies:\n  - {x: 0, y: 0, material: steel}\n  - {x: 0.01, y: 0, material: steel}\n");
  const WorldConfig c = worldConfigFor(s);
  EXPECT_FALSE(c.body_law.materials);
  EXPECT_EQ(c.body_law.mu, 0.2);
  EXPECT_EQ(c.body_law.zeta, dampingRatioForRestitution(0.9));
  EXPECT_EQ(c.wall_law.zeta, dampingRatioForRestitution(0.5));  // contact's, for the walls
  // A material equal to contact gives contact's law, field for field.
  const WorldConfig plain = worldConfigFor(sceneOf("bodies: [{x: 0, y: 0}]\n"));
  const WorldConfig same = worldConfigFor(sceneOf("materials: [{name: glass, restitution: 0.5, friction: 0.5}]\n"
                                                  "bodies: [{x: 0, y: 0, material: glass}]\n"));
  EXPECT_EQ(same.body_law.zeta, plain.body_law.zeta);
  EXPECT_EQ(same.body_law.mu, plain.body_law.mu);
  EXPECT_EQ(same.body_law.kn, plain.body_law.kn);
  EXPECT_FALSE(same.body_law.materials);
}

}  // namespace
}  // namespace crater
