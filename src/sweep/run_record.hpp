// What a sweep knows about one run folder: whether it is complete (so a resumed sweep
// skips it) or stopped part-way (so it continues from its checkpoint), and its row of the
// sweep table, read from summary.json.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "sweep/run_plan.hpp"

namespace crater {

/// OUT/runs/<run name>.
std::filesystem::path runFolder(const std::filesystem::path& out_dir, const PlannedRun& run);

/// True when the folder's summary.json says status "done" and its scene.yaml is the
/// planned one (a run of an edited sweep with other values is not complete).
bool runIsComplete(const std::filesystem::path& folder, const PlannedRun& run);

/// True when the folder holds a checkpoint.bin and its scene.yaml is the planned one: the
/// run was stopped part-way (Ctrl-C, SIGTERM, a kill) and continues from its checkpoint.
bool runCanResume(const std::filesystem::path& folder, const PlannedRun& run);

/// The table's header: run, the swept columns, then kSummaryColumns.
std::string tableHeader(const std::vector<std::string>& swept_columns);

/// One CSV line (no newline) for the run: its swept labels and its summary's figures;
/// status "pending" with empty figures when it has no summary.
std::string tableRow(const std::filesystem::path& folder, const PlannedRun& run);

/// The summary figures in the table, after the swept columns: each read from the summary's
/// top level, else from its projectile, else from bed.structure; depth_at_<key> for each key
/// of projectile.depth_at ("depth_at_0.001" ... "depth_at_rest"). The last two (wall
/// time, throughput) are the only ones that change between two identical sweeps.
extern const std::vector<std::string> kSummaryColumns;

}  // namespace crater
