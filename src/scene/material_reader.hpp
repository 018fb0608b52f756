// Reading `materials:`, `contacts:` and the bodies' `material:` keys (docs/interop.md,
// "Materials"). Internal to src/scene.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "scene/scene_def.hpp"
#include "scene/yaml_node_reader.hpp"

namespace crater {

/// Where a bed, projectile or body named its material and gave its own density.
struct MaterialUse {
  std::optional<NodeRef> material;
  std::optional<NodeRef> density;
};

/// The nodes the material checks point at, one MaterialUse per SceneDef entry.
struct MaterialNodes {
  MaterialUse bed;
  std::vector<MaterialUse> projectiles;
  std::vector<MaterialUse> bodies;
};

/// `material` of a bed, projectile or body map into `out` (a plain name; checked against
/// the table by resolveMaterialUses), and where it and `density` were.
MaterialUse readMaterialUse(const MapReader& map, std::string& out);

/// materials: a list of {name, density, youngs_modulus, poisson, restitution, friction};
/// names unique, the Hertz keys only under contact.model: hertz, restitution not under
/// contact.damping: lammps (whose gamma_n is one constant for every pair).
std::vector<MaterialDef> readMaterials(const NodeRef& ref, const ContactDef& contact);

/// contacts: a list of {pair: [a, b], restitution, friction}, a and b named in `materials`,
/// each unordered pair at most once, each entry giving restitution or friction.
std::vector<ContactPairDef> readContacts(const NodeRef& ref, const ContactDef& contact,
                                         const std::vector<MaterialDef>& materials);

/// Checks each use's name against scene.materials, and puts a material's density in the
/// body's (bed.density, projectile.density, bodies[i].density): a density the body gives
/// as well must agree with it.
void resolveMaterialUses(SceneDef& scene, const MaterialNodes& nodes);

}  // namespace crater
