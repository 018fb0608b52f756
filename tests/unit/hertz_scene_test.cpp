// The Hertz law's scene keys (contact.model, contact.youngs_modulus, contact.poisson,
// time.impact_speed): read once into the enum and numbers, written back with the same
// words, each model's keys only; the expected impact speed the Hertz step is taken at.
// Bad values are rows of scene_reader_test.cpp's table.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/errors.hpp"
#include "core/hertz_model.hpp"
#include "run/world_setup.hpp"
#include "scene/scene_reader.hpp"

namespace crater {
namespace {

const std::string kHertz = R"(name: hertz
contact: {model: hertz, youngs_modulus: 2.0e11, poisson: 0.3, restitution: 0.7}
domain: {width: 0.1, height: 0.2}
projectile: {diameter: 6e-3, velocity: [3, -4]}
time: {impact_speed: 12.5}
)";

TEST(HertzScene, ReadsTheModelAndItsConstants) {
  const SceneDef s = parseScene(kHertz, "hertz.yaml");
  EXPECT_EQ(s.contact.model, ContactModelKind::kHertz);
  EXPECT_EQ(s.contact.youngs_modulus, 2.0e11);
  EXPECT_EQ(s.contact.poisson, 0.3);
  EXPECT_EQ(s.time.impact_speed, 12.5);
  const SceneDef defaults = parseScene("contact: {model: hertz}\n", "d.yaml");
  EXPECT_EQ(defaults.contact.youngs_modulus, 6.3e10);
  EXPECT_EQ(defaults.contact.poisson, 0.24);
  EXPECT_FALSE(defaults.time.impact_speed.has_value());
  EXPECT_EQ(parseScene("name: a\n", "a.yaml").contact.model, ContactModelKind::kLinear);
  EXPECT_EQ(nameOf(ContactModelKind::kHertz), "hertz");
  EXPECT_EQ(choiceNamed<ContactModelKind>("linear"), ContactModelKind::kLinear);
}

TEST(HertzScene, WritesEachModelsOwnKeysAndReadsThemBack) {
  const SceneDef hertz = parseScene(kHertz, "hertz.yaml");
  const std::string text = writeScene(hertz);
  for (const char* line : {"model: hertz", "youngs_modulus: 2.0e+11", "poisson: 0.3", "impact_speed: 12.5"}) {
    EXPECT_NE(text.find(line), std::string::npos) << line << " not in\n" << text;
  }
  EXPECT_EQ(text.find("kt_ratio"), std::string::npos) << text;
  SceneDef back = parseScene(text, "hertz.yaml");
  EXPECT_EQ(back, hertz);

  const SceneDef linear = parseScene("name: a\n", "a.yaml");
  const std::string linear_text = writeScene(linear);
  EXPECT_NE(linear_text.find("model: linear"), std::string::npos) << linear_text;
  EXPECT_EQ(linear_text.find("youngs_modulus"), std::string::npos) << linear_text;
  EXPECT_EQ(linear_text.find("impact_speed"), std::string::npos) << linear_text;
  EXPECT_EQ(parseScene(linear_text, "a.yaml"), linear);
}

TEST(HertzScene, ExpectedImpactSpeed) {
  // Stated: taken as it is.
  EXPECT_EQ(expectedImpactSpeed(parseScene(kHertz, "hertz.yaml")), 12.5);
  // The projectile's 5 m/s, and a fall across the 0.2 m box under 9.81 m/s^2.
  const SceneDef dropped = parseScene(kHertz, "hertz.yaml", {"time={}"});
  EXPECT_DOUBLE_EQ(expectedImpactSpeed(dropped), std::sqrt(25.0 + 2.0 * 9.81 * 0.2));
  // Two bodies head on at 1 m/s each, in free space without gravity: 2 m/s.
  const SceneDef pair = parseScene(
      "contact: {model: hertz}\ngravity: [0, 0]\nbodies:\n  - {x: 0, y: 0, vx: 1}\n"
      "  - {x: 0.01, y: 0, vx: -1}\n  - {x: 0.02, y: 0, vy: 0.5}\n",
      "pair.yaml");
  EXPECT_DOUBLE_EQ(expectedImpactSpeed(pair), 2.0);
  // Nothing moves and nothing can fall.
  EXPECT_EQ(expectedImpactSpeed(parseScene("contact: {model: hertz}\ngravity: [0, 0]\n", "still.yaml")), 0.0);
}

// The laws a Hertz scene gives the world: one material's (4/3) E* and 8 G* for pairs and
// walls, Tsuji's alpha for each restitution, the expected impact speed; refused with a bed
// (the bed preparation has the linear law only) and where nothing sets an impact speed.
TEST(HertzScene, TheWorldConfigurationTakesTheHertzLaw) {
  const SceneDef s = parseScene(kHertz, "hertz.yaml", {"walls.restitution=0.4"});
  const WorldConfig c = worldConfigFor(s);
  const double e_star = 2.0e11 / (2.0 * (1.0 - 0.09));
  const double g_star = 2.0e11 / (2.0 * 1.3) / (2.0 * 1.7);
  for (const ContactLaw* law : {&c.body_law, &c.wall_law}) {
    EXPECT_TRUE(law->hertz);
    EXPECT_NEAR(law->hertz_modulus, 4.0 / 3.0 * e_star, 1e-6 * e_star);
    EXPECT_NEAR(law->mindlin, 8.0 * g_star, 1e-6 * g_star);
  }
  EXPECT_EQ(c.body_law.alpha, hertzDampingForRestitution(0.7));
  EXPECT_EQ(c.wall_law.alpha, hertzDampingForRestitution(0.4));
  EXPECT_EQ(c.impact_speed, 12.5);
  EXPECT_FALSE(worldConfigFor(parseScene("name: a\n", "a.yaml")).body_law.hertz);
  auto message = [](const std::string& text) {
    try {
      worldConfigFor(parseScene(text, "bad.yaml"));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("<no error>");
  };
  EXPECT_NE(message("contact: {model: hertz}\ngravity: [0, 0]\n").find("give time.impact_speed"), std::string::npos);
  EXPECT_NE(message("contact: {model: hertz}\ndomain: {width: 0.05, height: 0.1}\nbed: {count: 10}\n")
                .find("bad.yaml: contact.model: hertz with a bed"),
            std::string::npos);
}

}  // namespace
}  // namespace crater
