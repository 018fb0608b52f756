// The runs of a sweep: the cartesian product of its axes over the base scene, each run a
// list of --set values, its scene as read (so every value meets the scene checks before
// anything runs), its folder name and the key of the bed it needs.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "scene/scene_def.hpp"
#include "scene/sweep_def.hpp"

namespace crater {

struct PlannedRun {
  std::size_t index = 0;            ///< position in the plan (first axis slowest)
  std::string name;                 ///< folder under OUT/runs: "column=label_column=label"
  std::vector<std::string> labels;  ///< one per axis, the table's swept columns
  std::vector<std::string> sets;    ///< the sweep's set: values, then one per axis
  SceneDef scene;                   ///< the scene as run
  std::string scene_yaml;           ///< writeScene(scene): the run's scene.yaml
  std::string bed_key;              ///< bedCacheKey, empty when the run has no cached bed
};

struct RunPlan {
  SweepDef def;
  std::vector<PlannedRun> runs;
  std::vector<std::string> columns;  ///< the swept columns, one per axis
};

/// Expands the product and reads every run's scene. Throws InputError naming the sweep
/// file and the run when a value is not allowed.
RunPlan buildRunPlan(const SweepDef& def);

/// The distinct bed keys of `runs` (indices into plan.runs), in order of first use, each
/// with the first run that needs it.
std::vector<std::size_t> firstRunOfEachBed(const RunPlan& plan, const std::vector<std::size_t>& runs);

}  // namespace crater
