#include "sweep/run_plan.hpp"

#include <set>

#include "bed/bed_preparation.hpp"
#include "core/errors.hpp"
#include "run/material_laws.hpp"
#include "run/world_setup.hpp"
#include "scene/scene_reader.hpp"

namespace crater {
namespace {

/// "FILE:LINE:COL: vary[i]: " or "FILE:LINE:COL: set: " of the sweep entry whose --set the
/// scene reader refused ("--set KEY: ..."), so the message points into the sweep file;
/// empty when the fault is not one key's (a cross-field check of the base scene).
std::string sweepEntryOf(const SweepDef& def, const std::string& message) {
  auto names = [&](const std::string& key) { return message.starts_with("--set " + key + ":"); };
  for (std::size_t a = 0; a < def.axes.size(); ++a) {
    for (const std::string& key : def.axes[a].keys) {
      if (names(key)) return def.axes[a].where + ": vary[" + std::to_string(a) + "]: ";
    }
  }
  for (std::size_t k = 0; k < def.sets.size() && k < def.set_where.size(); ++k) {
    if (names(def.sets[k].substr(0, def.sets[k].find('=')))) return def.set_where[k] + ": set: ";
  }
  return "";
}

}  // namespace

RunPlan buildRunPlan(const SweepDef& def) {
  RunPlan plan;
  plan.def = def;
  std::size_t total = 1;
  for (const SweepAxisDef& axis : def.axes) {
    plan.columns.push_back(axis.column);
    total *= axis.values.size();
    if (total > 100000) throw InputError(def.source_path + ": the sweep has more than 100000 runs");
  }
  // Odometer over the axes, last axis fastest.
  std::vector<std::size_t> digit(def.axes.size(), 0);
  for (std::size_t k = 0; k < total; ++k) {
    PlannedRun run;
    run.index = k;
    run.sets = def.sets;
    for (std::size_t a = 0; a < def.axes.size(); ++a) {
      const SweepAxisDef& axis = def.axes[a];
      run.labels.push_back(axis.labels[digit[a]]);
      for (std::size_t key = 0; key < axis.keys.size(); ++key) {
        run.sets.push_back(axis.keys[key] + "=" + axis.values[digit[a]][key]);
      }
      if (!run.name.empty()) run.name += "_";
      // The last part of a dotted key names the folder part (projectile.diameter -> diameter).
      const std::size_t dot = axis.column.rfind('.');
      run.name += (dot == std::string::npos ? axis.column : axis.column.substr(dot + 1)) + "=" +
                  axis.labels[digit[a]];
    }
    try {
      run.scene = readScene(def.scene, run.sets);
    } catch (const InputError& e) {
      const std::string entry = sweepEntryOf(def, e.what());
      throw InputError((entry.empty() ? def.source_path + ": " : entry) + "run " + run.name + ": " +
                       e.what());
    }
    run.scene_yaml = writeScene(run.scene);
    if (run.scene.bed.present && run.scene.bed.cache) {
      run.bed_key = bedCacheKey(run.scene.bed, bedConfigFor(run.scene, worldConfigFor(run.scene)), run.scene.domain.width);
    }
    plan.runs.push_back(std::move(run));
    for (std::size_t a = def.axes.size(); a-- > 0;) {
      if (++digit[a] < def.axes[a].values.size()) break;
      digit[a] = 0;
    }
  }
  std::set<std::string> names;
  for (const PlannedRun& run : plan.runs) {
    if (!names.insert(run.name).second) {
      throw InputError(def.source_path + ": two runs would share the folder " + run.name +
                       "; give the axes distinct columns");
    }
  }
  return plan;
}

std::vector<std::size_t> firstRunOfEachBed(const RunPlan& plan, const std::vector<std::size_t>& runs) {
  std::set<std::string> seen;
  std::vector<std::size_t> first;
  for (std::size_t k : runs) {
    const std::string& key = plan.runs[k].bed_key;
    if (!key.empty() && seen.insert(key).second) first.push_back(k);
  }
  return first;
}

}  // namespace crater
