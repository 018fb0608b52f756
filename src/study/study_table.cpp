#include "study/study_table.hpp"

#include <cmath>
#include <cstdlib>

#include "io/atomic_file.hpp"

#ifndef CRATER_SOURCE_DIR
#define CRATER_SOURCE_DIR "."
#endif

namespace crater {

StudyTable::StudyTable(const std::vector<std::string>& columns) {
  out_.precision(10);
  for (std::size_t k = 0; k < columns.size(); ++k) out_ << (k ? "," : "") << columns[k];
  out_ << '\n';
}

StudyTable& StudyTable::cell(double value) {
  if (!first_) out_ << ',';
  first_ = false;
  if (std::isfinite(value)) {
    out_ << value;
  } else {
    out_ << "";  // a missing figure (no order where an error is at round-off) stays empty
  }
  return *this;
}

StudyTable& StudyTable::cell(const std::string& text) {
  if (!first_) out_ << ',';
  first_ = false;
  out_ << text;
  return *this;
}

StudyTable& StudyTable::cell(long long value) {
  if (!first_) out_ << ',';
  first_ = false;
  out_ << value;
  return *this;
}

void StudyTable::endRow() {
  out_ << '\n';
  first_ = true;
}

void StudyTable::write(const std::filesystem::path& path) const { writeFileAtomically(path, out_.str()); }

namespace {

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

std::string drawStudyPlots(const std::string& kind, const std::filesystem::path& dir) {
  // The script sits in the source tree; CRATER_PLOTS_SCRIPT points elsewhere if installed.
  std::filesystem::path script = std::filesystem::path(CRATER_SOURCE_DIR) / "scripts/plots/study_plots.py";
  if (const char* env = std::getenv("CRATER_PLOTS_SCRIPT"); env && *env) script = env;
  if (!std::filesystem::exists(script)) return "plots skipped: " + script.string() + " not found";
  // Debian's python3-matplotlib lives with /usr/bin/python3; a python3 earlier on PATH may
  // lack it, so try that one first.
  for (const char* python : {"/usr/bin/python3", "python3"}) {
    const std::string probe = std::string(python) + " -c 'import matplotlib' >/dev/null 2>&1";
    if (std::system(probe.c_str()) != 0) continue;
    const std::string command = std::string(python) + " " + quoted(script.string()) + " " + kind +
                                " " + quoted(dir.string()) + " 2>&1";
    if (std::system(command.c_str()) == 0) return "plots written (" + kind + "_*.png)";
    return "plots failed: " + command;
  }
  return "plots skipped: no python3 with matplotlib (Debian: apt-get install python3-matplotlib)";
}

}  // namespace crater
