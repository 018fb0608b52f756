#include "run/material_laws.hpp"

#include <algorithm>

#include "core/hertz_model.hpp"
#include "core/restitution_model.hpp"

namespace crater {
namespace {

constexpr const char* kContactMaterial = "contact";

MaterialValues valuesOf(const MaterialDef& m, const ContactDef& c) {
  return {m.name, m.restitution.value_or(c.restitution), m.friction.value_or(c.friction),
          m.youngs_modulus.value_or(c.youngs_modulus), m.poisson.value_or(c.poisson)};
}

bool anyBodyNames(const SceneDef& scene, const std::string& name) {
  if (scene.bed.present && scene.bed.material == name) return true;
  for (const ProjectileDef& p : scene.projectiles) {
    if (p.material == name) return true;
  }
  for (const BodyDef& b : scene.bodies) {
    if (b.material == name) return true;
  }
  return false;
}

/// The contacts: entry of the pair (a, b), either order, or null.
const ContactPairDef* entryOf(const SceneDef& scene, const std::string& a, const std::string& b) {
  for (const ContactPairDef& c : scene.contacts) {
    if ((c.pair[0] == a && c.pair[1] == b) || (c.pair[0] == b && c.pair[1] == a)) return &c;
  }
  return nullptr;
}

}  // namespace

std::vector<MaterialValues> usedMaterials(const SceneDef& scene) {
  std::vector<MaterialValues> used;
  if (scene.materials.empty()) return used;
  for (const MaterialDef& m : scene.materials) {
    if (anyBodyNames(scene, m.name)) used.push_back(valuesOf(m, scene.contact));
  }
  if (anyBodyNames(scene, "")) {
    MaterialDef own;
    own.name = kContactMaterial;
    used.push_back(valuesOf(own, scene.contact));
  }
  return used;
}

std::uint8_t materialIndexOf(const SceneDef& scene, const std::string& name) {
  const std::vector<MaterialValues> used = usedMaterials(scene);
  const std::string wanted = name.empty() ? kContactMaterial : name;
  for (std::size_t k = 0; k < used.size(); ++k) {
    if (used[k].name == wanted) return static_cast<std::uint8_t>(k);
  }
  return 0;
}

PairValues pairValues(const SceneDef& scene, const MaterialValues& a, const MaterialValues& b) {
  PairValues p{.a = a.name, .b = b.name};
  p.restitution = 0.5 * (a.restitution + b.restitution);
  p.friction = std::min(a.friction, b.friction);
  if (const ContactPairDef* entry = entryOf(scene, a.name, b.name)) {
    p.from_entry_restitution = entry->restitution.has_value();
    p.from_entry_friction = entry->friction.has_value();
    p.restitution = entry->restitution.value_or(p.restitution);
    p.friction = entry->friction.value_or(p.friction);
  }
  p.effective_modulus = hertzEffectiveModulus(a.youngs_modulus, a.poisson, b.youngs_modulus, b.poisson);
  p.effective_shear = mindlinEffectiveShear(a.youngs_modulus, a.poisson, b.youngs_modulus, b.poisson);
  return p;
}

namespace {

/// The law's constants for one pair.
MaterialPair lawPairOf(const PairValues& v, const ContactLaw& base) {
  MaterialPair m;
  m.mu = v.friction;
  m.zeta = base.lammps ? 0.0 : dampingRatioForRestitution(v.restitution);
  if (base.hertz) {
    m.alpha = hertzDampingForRestitution(v.restitution);
    m.hertz_modulus = 4.0 / 3.0 * v.effective_modulus;
    m.mindlin = 8.0 * v.effective_shear;
  }
  return m;
}

/// `law` with the constants of one pair and no table.
void putPair(ContactLaw& law, const MaterialPair& m) {
  law.mu = m.mu;
  if (law.lammps) return;  // the dashpot is m* gamma_n; materials give no restitution there
  law.zeta = m.zeta;
  if (law.hertz) {
    law.alpha = m.alpha;
    law.hertz_modulus = m.hertz_modulus;
    law.mindlin = m.mindlin;
  }
}

}  // namespace

void applyMaterials(const SceneDef& scene, WorldConfig& config) {
  const std::vector<MaterialValues> used = usedMaterials(scene);
  if (used.empty()) return;
  ContactLaw& law = config.body_law;
  if (used.size() == 1) {
    putPair(law, lawPairOf(pairValues(scene, used[0], used[0]), law));
    return;
  }
  const std::size_t n = used.size();
  std::vector<MaterialPair> pairs(n * n);
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = 0; b < n; ++b) pairs[a * n + b] = lawPairOf(pairValues(scene, used[a], used[b]), law);
  }
  law = lawWithMaterials(law, makeMaterialTable(law, n, pairs));
}

WorldConfig bedConfigFor(const SceneDef& scene, const WorldConfig& config) {
  WorldConfig bed = config;
  if (config.body_law.materials) {
    const std::uint8_t k = materialIndexOf(scene, scene.bed.material);
    bed.body_law = pairLaw(config.body_law, k, k);
  }
  return bed;
}

}  // namespace crater
