// The scene settings that are enums: every value has one name, the name reads back as that
// value, and a scene file read and written again keeps the names it was written with (the
// scene.yaml of a run folder is the same text as when these settings were strings).
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "scene/scene_choices.hpp"
#include "scene/scene_reader.hpp"

namespace crater {
namespace {

template <class E>
void expectNamesRoundTrip(std::size_t count) {
  const auto& names = ChoiceNames<E>::kNames;
  ASSERT_EQ(names.size(), count);
  std::set<std::string_view> seen;
  std::set<int> values;
  for (const ChoiceName<E>& c : names) {
    EXPECT_TRUE(seen.insert(c.name).second) << "name given twice: " << c.name;
    EXPECT_TRUE(values.insert(static_cast<int>(c.value)).second) << "value named twice: " << c.name;
    EXPECT_EQ(nameOf(c.value), c.name);
    const std::optional<E> back = choiceNamed<E>(c.name);
    ASSERT_TRUE(back.has_value()) << c.name;
    EXPECT_EQ(*back, c.value) << c.name;
  }
  EXPECT_FALSE(choiceNamed<E>("no-such-choice").has_value());
}

TEST(SceneChoices, EveryValueHasOneNameThatReadsBack) {
  expectNamesRoundTrip<FrictionCapKind>(2);
  expectNamesRoundTrip<DampingKind>(2);
  expectNamesRoundTrip<SizeKind>(4);
  expectNamesRoundTrip<PreparationKind>(1);
  expectNamesRoundTrip<RotationKind>(3);
  expectNamesRoundTrip<IntegratorKind>(2);
}

TEST(SceneChoices, TheNamesAreTheSceneFileWords) {
  // The words of docs/scene-keys.md, typed here by hand rather than taken from the table.
  EXPECT_EQ(nameOf(FrictionCapKind::kElastic), "elastic");
  EXPECT_EQ(nameOf(FrictionCapKind::kTotal), "total");
  EXPECT_EQ(nameOf(DampingKind::kRestitution), "restitution");
  EXPECT_EQ(nameOf(DampingKind::kLammps), "lammps");
  EXPECT_EQ(nameOf(SizeKind::kMono), "mono");
  EXPECT_EQ(nameOf(SizeKind::kUniform), "uniform");
  EXPECT_EQ(nameOf(SizeKind::kDiscrete), "discrete");
  EXPECT_EQ(nameOf(SizeKind::kNormal), "normal");
  EXPECT_EQ(nameOf(PreparationKind::kBallistic), "ballistic");
  EXPECT_EQ(nameOf(RotationKind::kFree), "free");
  EXPECT_EQ(nameOf(RotationKind::kLocked), "locked");
  EXPECT_EQ(nameOf(RotationKind::kDriven), "driven");
  EXPECT_EQ(nameOf(IntegratorKind::kVelocityVerlet), "velocity_verlet");
  EXPECT_EQ(nameOf(IntegratorKind::kSymplecticEuler), "symplectic_euler");
}

TEST(SceneChoices, AFileReadIsWrittenBackWithTheSameWords) {
  const SceneDef s = parseScene(R"(name: choices
contact: {friction_cap: total, damping: lammps, gamma_n: 3.0e5, gamma_t: 1.0e5}
domain: {width: 0.1, height: 0.1}
bed: {count: 10, size: {kind: uniform, min: 1.0e-3, max: 2.0e-3}, preparation: ballistic}
projectile: {rotation: driven}
bodies:
  - {x: 0.05, y: 0.05, rotation: locked}
time: {integrator: symplectic_euler}
)",
                                "choices.yaml");
  EXPECT_EQ(s.contact.friction_cap, FrictionCapKind::kTotal);
  EXPECT_EQ(s.contact.damping, DampingKind::kLammps);
  EXPECT_EQ(s.bed.size.kind, SizeKind::kUniform);
  EXPECT_EQ(s.projectiles.at(0).rotation, RotationKind::kDriven);
  EXPECT_EQ(s.bodies.at(0).rotation, RotationKind::kLocked);
  EXPECT_EQ(s.time.integrator, IntegratorKind::kSymplecticEuler);
  const std::string text = writeScene(s);
  for (const char* line : {"friction_cap: total", "damping: lammps", "gamma_n: 3.0e+05", "gamma_t: 1.0e+05",
                           "kind: uniform", "preparation: ballistic",
                           "rotation: driven", "rotation: locked", "integrator: symplectic_euler"}) {
    EXPECT_NE(text.find(line), std::string::npos) << line << " not in\n" << text;
  }
  const SceneDef again = parseScene(text, "written.yaml");
  EXPECT_EQ(again.time.integrator, IntegratorKind::kSymplecticEuler);
  EXPECT_EQ(again.contact, s.contact);
}

}  // namespace
}  // namespace crater
