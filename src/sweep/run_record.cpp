#include "sweep/run_record.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "run/projectile_summary.hpp"
#include "run/run_checkpoint.hpp"
#include "scene/number_text.hpp"

namespace crater {
namespace {

using Json = nlohmann::json;

std::string readText(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return {};
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

/// summary.json, or null when absent or unreadable (a run killed before writing it).
Json readSummary(const std::filesystem::path& folder) {
  const std::string text = readText(folder / "summary.json");
  if (text.empty()) return nullptr;
  return Json::parse(text, nullptr, /*allow_exceptions=*/false);
}

/// A JSON value as a CSV cell: numbers in shortest round-trip form, null as empty.
std::string cell(const Json& value) {
  if (value.is_null()) return "";
  if (value.is_boolean()) return value.get<bool>() ? "true" : "false";
  if (value.is_number_integer()) return value.dump();
  if (value.is_number()) return formatNumber(value.get<double>());
  if (value.is_string()) {
    std::string text = value.get<std::string>();
    if (text.find_first_of(",\"\n") == std::string::npos) return text;
    std::string quoted = "\"";
    for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
    return quoted + "\"";
  }
  return "";
}

/// The value at a dotted path ("projectile.max_depth") of the summary, or null.
Json at(const Json& summary, const std::string& path) {
  const Json* node = &summary;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    const std::string part = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (!node->is_object() || !node->contains(part)) return nullptr;
    node = &(*node)[part];
    if (dot == std::string::npos) return *node;
    start = dot + 1;
  }
}

const std::string kDepthAtPrefix = "depth_at_";

std::vector<std::string> summaryColumns() {
  std::vector<std::string> columns = {"status",   "max_depth", "final_depth",   "final_x_offset",
                                      "stop_time", "stopped",  "stop_criterion"};
  for (const std::string& key : depthAtKeys()) columns.push_back(kDepthAtPrefix + key);
  for (const char* c : {"impact_time", "impact_x", "impact_speed", "surface_y", "n_particles", "dt",
                        "steps", "sim_time", "max_overlap_ratio", "energy_balance_residual",
                        "packing_fraction", "coordination", "rattler_fraction", "psi6",
                        "crystalline_fraction", "surface_roughness", "wall_time_s",
                        "particle_steps_per_s"}) {
    columns.push_back(c);
  }
  return columns;
}

/// A column's value: depth_at_<key> is projectile.depth_at["<key>"] (its keys hold dots);
/// another column is the summary's top-level figure, else the projectile's, else the bed
/// structure's.
Json columnValue(const Json& summary, const std::string& column) {
  if (column.rfind(kDepthAtPrefix, 0) == 0) {
    const Json depth_at = at(summary, "projectile.depth_at");
    const std::string key = column.substr(kDepthAtPrefix.size());
    return depth_at.is_object() && depth_at.contains(key) ? depth_at[key] : Json();
  }
  Json value = at(summary, column);
  for (const char* section : {"projectile.", "bed.structure."}) {
    if (value.is_null()) value = at(summary, section + column);
  }
  return value;
}

}  // namespace

const std::vector<std::string> kSummaryColumns = summaryColumns();

std::filesystem::path runFolder(const std::filesystem::path& out_dir, const PlannedRun& run) {
  return out_dir / "runs" / run.name;
}

bool runIsComplete(const std::filesystem::path& folder, const PlannedRun& run) {
  const Json summary = readSummary(folder);
  if (!summary.is_object() || summary.value("status", "") != "done") return false;
  return readText(folder / "scene.yaml") == run.scene_yaml;
}

bool runCanResume(const std::filesystem::path& folder, const PlannedRun& run) {
  return std::filesystem::exists(checkpointPath(folder)) && readText(folder / "scene.yaml") == run.scene_yaml;
}

std::string tableHeader(const std::vector<std::string>& swept_columns) {
  std::string header = "run";
  for (const std::string& c : swept_columns) header += "," + c;
  for (const std::string& c : kSummaryColumns) header += "," + c;
  return header;
}

std::string tableRow(const std::filesystem::path& folder, const PlannedRun& run) {
  std::string row = run.name;
  for (const std::string& label : run.labels) row += "," + label;
  const Json summary = readSummary(folder);
  const bool have = summary.is_object();
  for (const std::string& column : kSummaryColumns) {
    row += ",";
    if (column == "status") {
      row += have ? cell(at(summary, "status")) : "pending";
      continue;
    }
    if (!have) continue;
    row += cell(columnValue(summary, column));
  }
  return row;
}

}  // namespace crater
