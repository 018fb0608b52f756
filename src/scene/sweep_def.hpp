// A sweep definition: a base scene, fixed --set values, and the axes whose cartesian product
// makes the runs (read by sweep_reader.hpp, planned and run by src/sweep/). Keys:
// docs/sweeps.md.
#pragma once

#include <string>
#include <vector>

namespace crater {

/// One swept key, or several keys that change together (a projectile diameter and the bed
/// sized for it): every entry is one `--set KEY=VALUE` per key of a run.
struct SweepAxisDef {
  std::vector<std::string> keys;    ///< vary[i].key, or vary[i].keys: dotted scene keys (as --set)
  std::string column;               ///< vary[i].column: its table column (default: the first key)
  /// values[entry][k]: the --set VALUE text of keys[k] (YAML, flow style)
  std::vector<std::vector<std::string>> values;
  std::vector<std::string> labels;  ///< the table text and folder-name part of each entry
  std::string where;                ///< "FILE:LINE:COL" of the axis, for messages
};

/// plot: which figures the plotting script draws from the table.
struct SweepPlotDef {
  std::string kind = "generic";  ///< plot.kind: generic | penetration | spin | convergence | none
  std::string x;                 ///< plot.x: column on the x axis (default: first axis)
  std::string group;             ///< plot.group: one curve per value (default: second axis)
  std::string ensemble;          ///< plot.ensemble: averaged over (default: "seed" if an axis)
};

struct SweepDef {
  std::string name = "sweep";            ///< name: the default output folder runs/<name>
  std::string source_path;               ///< the sweep file as given
  std::string scene;                     ///< scene: the base scene, resolved next to the file
  std::vector<std::string> sets;         ///< set: KEY=VALUE applied to every run, in order
  std::vector<std::string> set_where;    ///< "FILE:LINE:COL" of each sets entry, for messages
  std::vector<SweepAxisDef> axes;        ///< vary: the product, first axis slowest
  SweepPlotDef plot;
};

}  // namespace crater
