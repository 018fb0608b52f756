// A CSV table built row by row and written atomically; numbers in full precision.
#pragma once

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

namespace crater {

class StudyTable {
 public:
  explicit StudyTable(const std::vector<std::string>& columns);
  StudyTable& cell(double value);
  StudyTable& cell(const std::string& text);
  StudyTable& cell(long long value);
  void endRow();
  std::string text() const { return out_.str(); }
  void write(const std::filesystem::path& path) const;

 private:
  std::ostringstream out_;
  bool first_ = true;
};

/// Runs scripts/plots/study_plots.py KIND DIR with a python3 that has matplotlib; returns a
/// line saying what was drawn, or why the plots were skipped (the tables stand alone).
std::string drawStudyPlots(const std::string& kind, const std::filesystem::path& dir);

}  // namespace crater
