#include "support/test_support.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/restitution_model.hpp"

namespace crater::test {

ContactLaw makeLaw(double restitution, double friction, FrictionCap cap, double kn,
                   double kt_ratio) {
  ContactLaw law;
  law.kn = kn;
  law.kt = kt_ratio * kn;
  law.mu = friction;
  law.zeta = dampingRatioForRestitution(restitution);
  law.cap = cap;
  return law;
}

WorldConfig makeConfig(const ContactLaw& law, double dt_fraction, bool gravity) {
  WorldConfig config;
  config.body_law = law;
  config.wall_law = law;
  config.dt_fraction = dt_fraction;
  config.gravity = gravity ? Vec2(0.0, -9.81) : Vec2(0.0, 0.0);
  return config;
}

Walls boxWalls(double width, double height, bool left, bool right, bool bottom, bool top) {
  Walls w;
  w.width = width;
  w.height = height;
  w.present = {left, right, bottom, top};
  return w;
}

ProgramResult runCrater(const std::string& args, const std::filesystem::path& cwd) {
  const std::string command =
      "cd '" + cwd.string() + "' && '" + std::string(CRATER_BINARY) + "' " + args + " 2>&1";
  ProgramResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot run " + command);
  std::array<char, 4096> buffer{};
  std::size_t got = 0;
  while ((got = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.output.append(buffer.data(), got);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

int startCrater(const std::string& args, const std::filesystem::path& cwd,
                const std::filesystem::path& log) {
  // `exec` so that the pid is crater's own, not a shell's.
  const std::string command = "cd '" + cwd.string() + "' && exec '" + std::string(CRATER_BINARY) +
                              "' " + args + " >'" + log.string() + "' 2>&1";
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

int waitCrater(int pid) {
  int status = 0;
  if (::waitpid(pid, &status, 0) != pid) throw std::runtime_error("waitpid failed");
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return WIFSIGNALED(status) ? 128 + WTERMSIG(status) : -1;
}

std::vector<std::vector<std::string>> csvRows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    std::vector<std::string> cells;
    std::istringstream parts(line);
    for (std::string cell; std::getline(parts, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

bool underCi() {
  const char* ci = std::getenv("CI");
  return ci != nullptr && std::string(ci) == "true";
}

std::filesystem::path freshDirectory(const std::string& name) {
  // One folder per process: ctest runs the tests of one program in parallel processes.
  const auto dir = std::filesystem::temp_directory_path() /
                   ("crater-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

void writeFile(const std::filesystem::path& path, const std::string& text) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void addJitteredGrid(World& world, const JitteredGrid& grid) {
  std::uint64_t state = grid.seed;
  auto uniform = [&state] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) * (1.0 / 9007199254740992.0);
  };
  for (int row = 0; row < grid.rows; ++row) {
    for (int col = 0; col < grid.cols; ++col) {
      const double vx = grid.speed * (uniform() - 0.5), vy = grid.speed * (uniform() - 0.5);
      const double omega = grid.spin * (uniform() - 0.5), radius = 0.45e-3 + 0.1e-3 * uniform();
      world.add({.x = 1.0e-3 + col * grid.spacing, .y = 1.0e-3 + row * grid.spacing, .vx = vx,
                 .vy = vy, .omega = omega, .radius = radius});
    }
  }
}

}  // namespace crater::test
