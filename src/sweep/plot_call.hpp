// The sweep's figures: scripts/plot_sweep.py (matplotlib) run on the table, in a child
// process, so the C++ side needs no plotting library. The interpreter is $CRATER_PYTHON,
// else /usr/bin/python3 (Debian's, where python3-matplotlib installs), else python3 on PATH;
// the script is $CRATER_SCRIPTS_DIR/plot_sweep.py, else the source tree's scripts/.
#pragma once

#include <filesystem>

#include "scene/sweep_def.hpp"

namespace crater {

/// Runs the plotting script on OUT/sweep.csv into OUT/plots; returns its exit status
/// (0 done; anything else: the table stands, the figures are missing, and a line says why).
int plotSweep(const SweepDef& def, const std::filesystem::path& out_dir, bool quiet);

}  // namespace crater
