// A run folder as the viewer reads it: the stored states (listed again on refresh(), since a
// running or live run adds states while the page is open), a few of them kept decoded, the
// projectile's trajectory with its depth, and the run's file names the page may fetch.
// Safe to use from several request threads at once.
#pragma once

#include <cstddef>
#include <filesystem>
#include <list>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/snapshot.hpp"

namespace crater {

/// The projectile's path from trajectory.csv (or trajectory.csv.part while the run goes).
struct TrajectoryTable {
  std::vector<double> t, x, y, vx, vy, omega;  ///< [s], [m], [m/s], [rad/s]
  /// Depth of the projectile's lowest point below the free surface before impact, positive
  /// downward: surface_y - (y - R) [m]; empty when the surface is unknown.
  std::vector<double> depth;
  double surface_y = 0.0;  ///< [m]; NaN when unknown
  double radius = 0.0;     ///< projectile radius [m]; 0 when unknown
};

/// Reads trajectory CSV text (header t,x,y,vx,vy,omega,...): rows that do not parse (a row
/// cut short by a run in progress) are skipped.
TrajectoryTable parseTrajectoryCsv(const std::string& text);

class RunReader {
 public:
  /// Throws InputError when `run_dir` is not a folder.
  explicit RunReader(std::filesystem::path run_dir, std::size_t cached_states = 6);

  /// Lists states/ again; returns how many there are.
  int refresh();
  int stateCount() const;
  /// State `index` (0..stateCount()-1), decoded once and kept among the last few used.
  /// Throws InputError for a damaged file.
  std::shared_ptr<const Snapshot> state(int index);

  /// The trajectory with depths (surface from summary.json, else from the first state).
  TrajectoryTable trajectory();

  /// The text of a run file (name already checked by checkedRunFileName); empty optional
  /// when it does not exist (yet).
  std::optional<std::string> runFile(const std::string& name) const;

  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
  std::size_t cached_states_;
  mutable std::mutex mutex_;
  std::vector<std::filesystem::path> states_;
  std::list<std::pair<int, std::shared_ptr<const Snapshot>>> cache_;  ///< most recent first
};

}  // namespace crater
