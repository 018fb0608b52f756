#include "scene/material_reader.hpp"

#include <algorithm>
#include <cctype>

#include "core/material_table.hpp"
#include "scene/did_you_mean.hpp"
#include "scene/number_text.hpp"

namespace crater {
namespace {

const Keys kMaterialKeys{"name", "density", "youngs_modulus", "poisson", "restitution", "friction"};
const Keys kContactPairKeys{"pair", "restitution", "friction"};

/// A material's name: letters, digits, '-', '_' and '.', as a folder name is.
std::string readMaterialName(const NodeRef& ref) {
  const std::string name = readText(ref);
  bool plain = !name.empty() && name.size() <= 64;
  for (const char c : name) {
    plain = plain && (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.');
  }
  if (!plain) ref.fail("must be a name of letters, digits, '-', '_' and '.' (at most 64), got " + ref.given());
  return name;
}

Keys namesOf(const std::vector<MaterialDef>& materials) {
  Keys names;
  for (const MaterialDef& m : materials) names.push_back(m.name);
  return names;
}

/// Fails at `ref` unless `name` is one of the materials: the known ones are listed.
void requireKnown(const NodeRef& ref, const std::string& name, const std::vector<MaterialDef>& materials) {
  for (const MaterialDef& m : materials) {
    if (m.name == name) return;
  }
  const Keys known = namesOf(materials);
  if (known.empty()) {
    ref.fail("names material '" + name + "', but the scene has no materials: list; add materials: [{name: " + name +
             ", ...}] or remove the key");
  }
  std::string hint;
  if (const auto close = closestMatch(name, known)) hint = " (did you mean '" + *close + "'?)";
  ref.fail("unknown material '" + name + "'" + hint + "; known: " + joinNames(known));
}

/// The keys of `map` that contact.damping: lammps or the linear model do not read.
void refuseInapplicable(const MapReader& map, const ContactDef& contact, std::string_view where) {
  if (contact.model != ContactModelKind::kHertz) {
    for (const char* key : {"youngs_modulus", "poisson"}) {
      if (const auto given = map.get(key)) {
        given->fail("applies only to contact.model: hertz (the linear law's k_n is one pair stiffness, "
                    "contact.kn, not a material's); add contact.model: hertz or remove " +
                    std::string(where) + "." + key);
      }
    }
  }
  if (contact.damping == DampingKind::kLammps) {
    if (const auto given = map.get("restitution")) {
      given->fail("does not apply under contact.damping: lammps, whose dashpot m* gamma_n is one constant "
                  "for every pair (gran/hooke/history); allowed per material and pair: friction (and density)");
    }
  }
}

}  // namespace

MaterialUse readMaterialUse(const MapReader& map, std::string& out) {
  MaterialUse use{map.get("material"), map.get("density")};
  if (use.material) out = readMaterialName(*use.material);
  return use;
}

std::vector<MaterialDef> readMaterials(const NodeRef& ref, const ContactDef& contact) {
  std::vector<MaterialDef> materials;
  const std::vector<NodeRef> entries = readList(ref, "material maps {name: .., density: .., friction: ..}");
  if (entries.size() > kMaxMaterials) {
    ref.fail("has " + std::to_string(entries.size()) + " materials; at most " + std::to_string(kMaxMaterials) +
             " are allowed");
  }
  for (const NodeRef& entry : entries) {
    const MapReader map(entry, kMaterialKeys);
    const auto name = map.get("name");
    if (!name) entry.fail("missing key 'name': a material needs a name that bodies and contacts[].pair use");
    MaterialDef m;
    m.name = readMaterialName(*name);
    if (m.name == "contact") {
      name->fail("'contact' is the name of contact's own values (bodies that name no material); choose another");
    }
    for (const MaterialDef& before : materials) {
      if (before.name == m.name) name->fail("material '" + m.name + "' is defined twice; each name once");
    }
    refuseInapplicable(map, contact, entry.key());
    map.optionalNumber("density", m.density, Bound::positive());
    map.optionalNumber("youngs_modulus", m.youngs_modulus, Bound::positive());
    map.optionalNumber("poisson", m.poisson, Bound{-1.0, 0.5, true, false});
    map.optionalNumber("restitution", m.restitution, Bound::unitOpenClosed());
    map.optionalNumber("friction", m.friction, Bound::nonNegative());
    materials.push_back(m);
  }
  return materials;
}

std::vector<ContactPairDef> readContacts(const NodeRef& ref, const ContactDef& contact,
                                         const std::vector<MaterialDef>& materials) {
  std::vector<ContactPairDef> pairs;
  for (const NodeRef& entry : readList(ref, "pair maps {pair: [a, b], restitution: .., friction: ..}")) {
    const MapReader map(entry, kContactPairKeys);
    const auto pair = map.get("pair");
    if (!pair) entry.fail("missing key 'pair': an entry names its two materials, pair: [a, b]");
    const std::vector<NodeRef> names = readList(*pair, "two material names [a, b]");
    if (names.size() != 2) pair->fail("must name two materials [a, b] (a = b for a like pair), got " + pair->given());
    ContactPairDef c;
    for (std::size_t k = 0; k < 2; ++k) {
      c.pair[k] = readMaterialName(names[k]);
      requireKnown(names[k], c.pair[k], materials);
    }
    for (const ContactPairDef& before : pairs) {
      const bool same = (before.pair[0] == c.pair[0] && before.pair[1] == c.pair[1]) ||
                        (before.pair[0] == c.pair[1] && before.pair[1] == c.pair[0]);
      if (same) pair->fail("the pair [" + c.pair[0] + ", " + c.pair[1] + "] has an entry already; each pair once");
    }
    refuseInapplicable(map, contact, entry.key());
    map.optionalNumber("restitution", c.restitution, Bound::unitOpenClosed());
    map.optionalNumber("friction", c.friction, Bound::nonNegative());
    if (!c.restitution && !c.friction) {
      entry.fail("gives neither restitution nor friction; an entry sets at least one of them");
    }
    pairs.push_back(c);
  }
  return pairs;
}

namespace {

/// One body's use: its name known, and the material's density agreeing with its own.
void resolveUse(const MaterialUse& use, const std::string& name, const std::vector<MaterialDef>& materials,
                double& density) {
  if (name.empty()) return;
  requireKnown(*use.material, name, materials);
  const MaterialDef& m = *std::find_if(materials.begin(), materials.end(),
                                       [&](const MaterialDef& d) { return d.name == name; });
  if (!m.density) return;
  if (use.density && density != *m.density) {
    use.density->fail("is " + formatNumber(density) + " but material '" + name + "' has density " +
                      formatNumber(*m.density) + "; give the density in one place (or the same value in both)");
  }
  density = *m.density;
}

}  // namespace

void resolveMaterialUses(SceneDef& scene, const MaterialNodes& nodes) {
  if (scene.bed.present) resolveUse(nodes.bed, scene.bed.material, scene.materials, scene.bed.density);
  for (std::size_t k = 0; k < scene.projectiles.size(); ++k) {
    resolveUse(nodes.projectiles[k], scene.projectiles[k].material, scene.materials, scene.projectiles[k].density);
  }
  for (std::size_t k = 0; k < scene.bodies.size(); ++k) {
    resolveUse(nodes.bodies[k], scene.bodies[k].material, scene.materials, scene.bodies[k].density);
  }
}

}  // namespace crater
