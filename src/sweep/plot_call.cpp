#include "sweep/plot_call.hpp"

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#ifndef CRATER_SCRIPTS_DIR
#define CRATER_SCRIPTS_DIR "scripts"
#endif

namespace crater {
namespace {

/// 'text' for /bin/sh, with every ' written '\''.
std::string shellQuoted(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::string pythonInterpreter() {
  if (const char* chosen = std::getenv("CRATER_PYTHON"); chosen && *chosen) return chosen;
  std::error_code error;
  if (std::filesystem::exists("/usr/bin/python3", error)) return "/usr/bin/python3";
  return "python3";
}

std::filesystem::path scriptPath() {
  if (const char* dir = std::getenv("CRATER_SCRIPTS_DIR"); dir && *dir) {
    return std::filesystem::path(dir) / "plot_sweep.py";
  }
  return std::filesystem::path(CRATER_SCRIPTS_DIR) / "plot_sweep.py";
}

}  // namespace

int plotSweep(const SweepDef& def, const std::filesystem::path& out_dir, bool quiet) {
  if (def.plot.kind == "none") return 0;
  const std::filesystem::path script = scriptPath();
  std::error_code error;
  if (!std::filesystem::is_regular_file(script, error)) {
    std::fprintf(stderr, "sweep: no plots: %s not found (set CRATER_SCRIPTS_DIR)\n", script.c_str());
    return 1;
  }
  std::string command = shellQuoted(pythonInterpreter()) + " " + shellQuoted(script.string()) +
                        " --table " + shellQuoted((out_dir / "sweep.csv").string()) + " --runs " +
                        shellQuoted((out_dir / "runs").string()) + " --out " +
                        shellQuoted((out_dir / "plots").string()) + " --kind " + def.plot.kind;
  if (!def.plot.x.empty()) command += " --x " + shellQuoted(def.plot.x);
  if (!def.plot.group.empty()) command += " --group " + shellQuoted(def.plot.group);
  if (!def.plot.ensemble.empty()) command += " --ensemble " + shellQuoted(def.plot.ensemble);
  if (quiet) command += " --quiet";
  std::fflush(nullptr);
  const int status = std::system(command.c_str());
  const int code = status == -1 ? 127 : WIFEXITED(status) ? WEXITSTATUS(status) : 128;
  if (code != 0) {
    std::fprintf(stderr,
                 "sweep: the plotting script failed (exit %d); the table %s stands. It needs "
                 "python3 with matplotlib (Debian: python3-matplotlib; or set CRATER_PYTHON)\n",
                 code, (out_dir / "sweep.csv").c_str());
  }
  return code;
}

}  // namespace crater
