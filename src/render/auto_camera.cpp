#include "render/auto_camera.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/errors.hpp"

namespace crater {
namespace {

struct Extent {
  double x0 = HUGE_VAL, y0 = HUGE_VAL, x1 = -HUGE_VAL, y1 = -HUGE_VAL;
  bool empty() const { return !(x1 >= x0); }
  void add(double x, double y, double r) {
    x0 = std::min(x0, x - r);
    x1 = std::max(x1, x + r);
    y0 = std::min(y0, y - r);
    y1 = std::max(y1, y + r);
  }
};

Extent extentOf(const Snapshot& s, BodyKind kind) {
  Extent e;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind[i] == kind) e.add(s.x[i], s.y[i], s.radius[i]);
  }
  return e;
}

}  // namespace

bool hasGrains(const Snapshot& snapshot) {
  for (const BodyKind kind : snapshot.kind) {
    if (kind == BodyKind::kGrain) return true;
  }
  return false;
}

std::optional<WorldWindow> autoWindow(const Camera& camera, const Snapshot& start) {
  if (!hasGrains(start)) return std::nullopt;
  const Extent bed = extentOf(start, BodyKind::kGrain);
  const Extent projectile = extentOf(start, BodyKind::kProjectile);
  Extent r = bed;
  r.y1 = bed.y1 + camera.splash * (bed.y1 - bed.y0);
  if (start.box_width > 0.0) {  // the side walls, where grains thrown sideways stop
    r.x0 = std::min(r.x0, 0.0);
    r.x1 = std::max(r.x1, start.box_width);
  }
  if (!projectile.empty()) {
    r.x0 = std::min(r.x0, projectile.x0);
    r.x1 = std::max(r.x1, projectile.x1);
    r.y0 = std::min(r.y0, projectile.y0);
    r.y1 = std::max(r.y1, projectile.y1);
  }
  const double m = camera.margin * std::max(r.x1 - r.x0, r.y1 - r.y0);
  return WorldWindow{r.x0 - m, r.y0 - m, r.x1 + m, r.y1 + m};
}

Camera fixedCamera(Camera camera, const std::optional<WorldWindow>& window) {
  if (camera.mode != Camera::Mode::kAuto) return camera;
  if (!window) {
    camera.mode = Camera::Mode::kDomain;
    return camera;
  }
  camera.mode = Camera::Mode::kWindow;
  camera.x0 = (*window)[0];
  camera.y0 = (*window)[1];
  camera.x1 = (*window)[2];
  camera.y1 = (*window)[3];
  return camera;
}

std::filesystem::path cameraWindowPath(const std::filesystem::path& run_dir) {
  return run_dir / "camera_window.txt";
}

namespace {

struct Record {
  std::string output;
  double splash = 0, margin = 0;
  WorldWindow window{};
};

std::vector<Record> readRecords(const std::filesystem::path& path) {
  std::vector<Record> records;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    Record r;
    if (fields >> r.output >> r.splash >> r.margin >> r.window[0] >> r.window[1] >> r.window[2] >>
        r.window[3]) {
      records.push_back(r);
    }
  }
  return records;
}

}  // namespace

void storeAutoWindow(const std::filesystem::path& run_dir, const std::string& output,
                     const Camera& camera, const WorldWindow& window) {
  const std::filesystem::path path = cameraWindowPath(run_dir);
  std::vector<Record> records;
  for (const Record& r : readRecords(path)) {
    if (r.output != output) records.push_back(r);
  }
  records.push_back({output, camera.splash, camera.margin, window});
  std::ostringstream text;
  text << "# The auto camera's windows, from the run's first state: output splash margin x0 y0 "
          "x1 y1 [-, -, m]\n";
  char line[256];
  for (const Record& r : records) {
    std::snprintf(line, sizeof line, "%s %.17g %.17g %.17g %.17g %.17g %.17g\n", r.output.c_str(),
                  r.splash, r.margin, r.window[0], r.window[1], r.window[2], r.window[3]);
    text << line;
  }
  // Written beside and renamed, so a reader never sees half a file.
  const std::filesystem::path part = path.string() + ".part";
  {
    std::ofstream out(part, std::ios::trunc);
    out << text.str();
    if (!out) throw InputError("cannot write " + part.string());
  }
  std::filesystem::rename(part, path);
}

std::optional<WorldWindow> storedAutoWindow(const std::filesystem::path& run_dir,
                                            const std::string& output, const Camera& camera) {
  for (const Record& r : readRecords(cameraWindowPath(run_dir))) {
    // Read back exactly as written (%.17g), so equal parameters compare equal.
    if (r.output == output && r.splash == camera.splash && r.margin == camera.margin) {
      return r.window;
    }
  }
  return std::nullopt;
}

Camera runCamera(const Camera& camera, const std::filesystem::path& run_dir,
                 const std::string& output, const Snapshot& first_state) {
  if (camera.mode != Camera::Mode::kAuto) return camera;
  if (!hasGrains(first_state)) return fixedCamera(camera, std::nullopt);
  const std::optional<WorldWindow> stored = storedAutoWindow(run_dir, output, camera);
  return fixedCamera(camera, stored ? stored : autoWindow(camera, first_state));
}

}  // namespace crater
