// The structure of a scene's prepared bed (analysis/bed_structure.hpp) where the scene puts
// it and strikes it, for summary.json's bed.structure and for crater check. Measured once
// per run on the bed as prepared (or loaded from the cache), before the first step: the
// tessellation of a 16,000-grain bed takes milliseconds, so it is not cached.
#pragma once

#include <nlohmann/json.hpp>

#include "analysis/bed_structure.hpp"
#include "bed/bed_preparation.hpp"
#include "scene/scene_def.hpp"

namespace crater {

/// The roughness window's half width: 1.5 projectile diameters (a window three diameters
/// wide) with a projectile, else 10 mean grain diameters [m].
double roughnessHalfWidth(const SceneDef& scene, double mean_grain_diameter);

/// The structure of `bed` in the scene's box, its roughness measured around impact_x [m].
BedStructure structureOfBed(const PreparedBed& bed, const SceneDef& scene, double impact_x);

/// bed.structure as written to summary.json: packing_fraction, coordination,
/// rattler_fraction, psi6, crystalline_fraction, surface_roughness, neighbour_rule, and the
/// bulk window and its grain count; NaN figures as null.
nlohmann::json bedStructureJson(const BedStructure& s);

}  // namespace crater
