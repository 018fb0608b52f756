#include "view/run_reader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <tuple>

#include <nlohmann/json.hpp>

#include "analysis/free_surface.hpp"
#include "core/errors.hpp"
#include "io/state_store.hpp"

namespace crater {
namespace {

std::optional<std::string> readText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The free surface under the projectile of a state, as the run measures it (median of
/// column tops within max(R, 5 mean grain diameters) of it); NaN without grains or projectile.
std::pair<double, double> surfaceAndRadius(const Snapshot& s) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> x, y, r;
  std::size_t projectile = s.size();
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind[i] == BodyKind::kGrain) {
      x.push_back(s.x[i]);
      y.push_back(s.y[i]);
      r.push_back(s.radius[i]);
    } else if (s.kind[i] == BodyKind::kProjectile && projectile == s.size()) {
      projectile = i;
    }
  }
  if (projectile == s.size()) return {nan, 0.0};
  const double radius = s.radius[projectile];
  if (x.empty()) return {nan, radius};
  double mean_d = 0.0;
  for (const double v : r) mean_d += 2.0 * v / static_cast<double>(r.size());
  return {freeSurfaceHeight(x, y, r, s.x[projectile], std::max(radius, 5.0 * mean_d)), radius};
}

}  // namespace

TrajectoryTable parseTrajectoryCsv(const std::string& text) {
  TrajectoryTable table;
  table.surface_y = std::numeric_limits<double>::quiet_NaN();
  std::istringstream lines(text);
  std::string line;
  bool header = true;
  while (std::getline(lines, line)) {
    if (header) {
      header = false;
      continue;
    }
    double v[6];
    int read = 0;
    const char* p = line.c_str();
    while (read < 6) {
      char* stop = nullptr;
      v[read] = std::strtod(p, &stop);
      if (stop == p || !std::isfinite(v[read])) break;
      ++read;
      p = stop;
      if (*p == ',') ++p;
    }
    if (read < 6) continue;  // cut short, or not numbers
    table.t.push_back(v[0]);
    table.x.push_back(v[1]);
    table.y.push_back(v[2]);
    table.vx.push_back(v[3]);
    table.vy.push_back(v[4]);
    table.omega.push_back(v[5]);
  }
  return table;
}

RunReader::RunReader(std::filesystem::path run_dir, std::size_t cached_states)
    : dir_(std::move(run_dir)), cached_states_(std::max<std::size_t>(cached_states, 1)) {
  std::error_code error;
  if (!std::filesystem::is_directory(dir_, error)) {
    throw InputError(dir_.string() + ": no such run folder (make one with crater run SCENE.yaml)");
  }
  refresh();
}

int RunReader::refresh() {
  std::vector<std::filesystem::path> listed = listStates(dir_);
  std::lock_guard lock(mutex_);
  // A state file never changes once written; only new ones appear (or all go, when a run
  // is started again into the folder: then the decoded ones are stale).
  if (listed.size() < states_.size()) cache_.clear();
  states_ = std::move(listed);
  return static_cast<int>(states_.size());
}

int RunReader::stateCount() const {
  std::lock_guard lock(mutex_);
  return static_cast<int>(states_.size());
}

std::shared_ptr<const Snapshot> RunReader::state(int index) {
  std::filesystem::path path;
  {
    std::lock_guard lock(mutex_);
    if (index < 0 || index >= static_cast<int>(states_.size())) {
      throw InputError("no stored state " + std::to_string(index));
    }
    for (auto it = cache_.begin(); it != cache_.end(); ++it) {
      if (it->first == index) {
        cache_.splice(cache_.begin(), cache_, it);
        return cache_.front().second;
      }
    }
    path = states_[static_cast<std::size_t>(index)];
  }
  // Decoded outside the lock: other requests go on meanwhile.
  auto snapshot = std::make_shared<const Snapshot>(readState(path));
  std::lock_guard lock(mutex_);
  cache_.emplace_front(index, snapshot);
  while (cache_.size() > cached_states_) cache_.pop_back();
  return snapshot;
}

TrajectoryTable RunReader::trajectory() {
  std::optional<std::string> text = readText(dir_ / "trajectory.csv");
  if (!text) text = readText(dir_ / "trajectory.csv.part");
  TrajectoryTable table = parseTrajectoryCsv(text.value_or(""));
  if (table.t.empty()) return table;

  double surface = std::numeric_limits<double>::quiet_NaN(), radius = 0.0;
  if (stateCount() > 0) std::tie(surface, radius) = surfaceAndRadius(*state(0));
  if (const auto summary = readText(dir_ / "summary.json")) {
    const auto json = nlohmann::json::parse(*summary, nullptr, false);
    if (!json.is_discarded() && json.contains("projectile") &&
        json["projectile"].contains("surface_y") && json["projectile"]["surface_y"].is_number()) {
      surface = json["projectile"]["surface_y"].get<double>();
    }
  }
  table.surface_y = surface;
  table.radius = radius;
  if (std::isfinite(surface) && radius > 0.0) {
    for (const double y : table.y) table.depth.push_back(surface - (y - radius));
  }
  return table;
}

std::optional<std::string> RunReader::runFile(const std::string& name) const {
  // The name is one of a fixed few (checkedRunFileName), so this stays inside dir_.
  std::optional<std::string> text = readText(dir_ / name);
  if (!text && name.ends_with(".csv")) text = readText(dir_ / (name + ".part"));
  return text;
}

}  // namespace crater
