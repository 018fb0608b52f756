// What `crater check` reports about a scene, as data: the bodies grouped by kind, size,
// density and motion, the contact time, the step and its stability limit, the damping
// that gives the asked restitution, the estimated steps and run time, and the prepared
// bed's structure. The check command prints it; the Python module returns it as a dict.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "analysis/bed_structure.hpp"
#include "core/time_step.hpp"
#include "scene/scene_def.hpp"

namespace crater {

/// Bodies alike in kind, radius, density and motion: one line of `crater check`.
struct CheckedBodyGroup {
  std::string label;       ///< "lightest grain", "body", "projectile"
  std::int64_t count = 0;
  double radius = 0.0;     ///< [m]
  double mass = 0.0;       ///< [kg]
  double inertia = 0.0;    ///< I = m r^2 / 2 [kg m^2]
  std::string material;    ///< its materials[i].name; empty: contact's
};

/// One pair of the materials the bodies use (docs/interop.md, "Materials").
struct CheckedMaterialPair {
  std::string a, b;
  double restitution = 0.0, friction = 0.0;  ///< [-]
  bool restitution_from_entry = false, friction_from_entry = false;  ///< else the mixing rule
  double damping = 0.0;            ///< zeta (linear) or alpha (hertz) that gives e; 0 under lammps
  double effective_modulus = 0.0;  ///< E* [Pa], hertz only
};

/// A bed read from a file (bed.file): checked, not relaxed.
struct CheckedGivenBed {
  std::string file;
  std::int64_t grains = 0;
  double r_min = 0.0, r_max = 0.0;  ///< [m]
};

struct SceneCheck {
  std::string name, source_path;
  std::int64_t bodies = 0;
  std::optional<CheckedGivenBed> given_bed;
  std::vector<CheckedBodyGroup> groups;
  std::vector<CheckedMaterialPair> material_pairs;  ///< every pair of used materials; empty without
  double restitution = 0.0;             ///< asked for [-]
  double damping_ratio = 0.0;           ///< zeta of the clipped model that gives it [-]
  double textbook_damping_ratio = 0.0;  ///< the unclipped formula's zeta [-]
  double textbook_restitution = 0.0;    ///< what the clipped model measures with that zeta [-]
  bool lammps_damping = false;          ///< contact.damping: lammps (the four above unused)
  double gamma_n = 0.0, wall_gamma_n = 0.0, gamma_t = 0.0;  ///< lammps damping [1/s]
  StepChoice step;
  bool dt_given = false;                ///< time.dt given, else dt_fraction * t_c
  double end_time = 0.0;                ///< [s]
  double steps = 0.0;                   ///< ceil(end / dt)
  double nominal_rate = 0.0;            ///< particle-steps/s the estimate assumes
  double run_time_estimate = 0.0;       ///< [s]
};

/// The figures of `crater check` for a valid scene. Reads a given bed (InputError for bad
/// rows). Does not refuse a step above its limit: the caller says so after reporting it.
SceneCheck checkSceneFigures(const SceneDef& scene);

/// The bed's structure: a deposited bed's where it is in the cache or, with `prepare`, after
/// preparing it; a given bed's from its file (never from the cache, whose beds are deposited
/// ones), where it needs no relaxation or `prepare` asks for it. Nothing for a scene without
/// a bed or a bed not ready. `from_cache` and `given` say which.
struct CheckedBedStructure {
  BedStructure structure;
  double surface_height = 0.0;     ///< median column top across the box [m]
  double lowest_column_top = 0.0;  ///< the highest bed.level that levels the surface [m]
  bool from_cache = false;
  bool given = false;
};
std::optional<CheckedBedStructure> checkBedStructure(const SceneDef& scene, bool prepare);

}  // namespace crater
