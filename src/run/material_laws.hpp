// A scene's materials as the world takes them (docs/interop.md, "Materials"): which
// materials the bodies use, each body's index, and each pair's constants by its
// `contacts:` entry or the mixing rules:
//   restitution  e_ij = (e_i + e_j) / 2
//   friction     mu_ij = min(mu_i, mu_j)
//   Hertz        E*_ij = 1 / ((1 - nu_i^2) / E_i + (1 - nu_j^2) / E_j),
//                G*_ij = 1 / ((2 - nu_i) / G_i + (2 - nu_j) / G_j), G = E / (2 (1 + nu))
// A material's absent key is contact's (contact.restitution, .friction, .youngs_modulus,
// .poisson); a body that names no material is of contact's own, called "contact" here.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/material_table.hpp"
#include "core/world.hpp"
#include "scene/scene_def.hpp"

namespace crater {

/// One material's values, contact's where it gives none.
struct MaterialValues {
  std::string name;
  double restitution = 0.0, friction = 0.0, youngs_modulus = 0.0, poisson = 0.0;
};

/// The constants of one pair of materials and where they came from.
struct PairValues {
  std::string a, b;
  double restitution = 0.0, friction = 0.0;
  double effective_modulus = 0.0;  ///< E* [Pa]
  double effective_shear = 0.0;    ///< G* [Pa]
  bool from_entry_restitution = false, from_entry_friction = false;  ///< a contacts: entry gave it
};

/// The materials the scene's bodies use, in the order of `materials:` (the ones no body
/// names left out), and "contact" last where some body names none. Empty without materials.
std::vector<MaterialValues> usedMaterials(const SceneDef& scene);

/// The index in usedMaterials of a body naming `name` (empty: contact's); 0 with one or none.
std::uint8_t materialIndexOf(const SceneDef& scene, const std::string& name);

/// The pair (a, b) of used materials by its contacts: entry, else the mixing rules.
PairValues pairValues(const SceneDef& scene, const MaterialValues& a, const MaterialValues& b);

/// Puts the materials into the body law of `config` (made from `contact` by worldConfigFor):
/// with one used material its values replace contact's in the law (no table, the pair loop
/// as without materials); with two or more, the table of every pair (material_table.hpp).
/// Walls keep walls.friction and walls.restitution against every material.
void applyMaterials(const SceneDef& scene, WorldConfig& config);

/// `config` for the bed's preparation or relaxation: its body law that of the bed's material
/// with itself, without a table (the bed's grains are all of one material).
WorldConfig bedConfigFor(const SceneDef& scene, const WorldConfig& config);

}  // namespace crater
