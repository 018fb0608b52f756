#include "render/camera.hpp"

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"
#include "render/auto_camera.hpp"

namespace crater {
namespace {

struct Rect {
  double x0, y0, x1, y1;
};

// Every body's extent, for free-space scenes (no box).
Rect bodiesExtent(const Snapshot& s) {
  if (s.size() == 0) return {-0.01, -0.01, 0.01, 0.01};
  Rect r{s.x[0], s.y[0], s.x[0], s.y[0]};
  for (std::size_t i = 0; i < s.size(); ++i) {
    r.x0 = std::min(r.x0, s.x[i] - s.radius[i]);
    r.x1 = std::max(r.x1, s.x[i] + s.radius[i]);
    r.y0 = std::min(r.y0, s.y[i] - s.radius[i]);
    r.y1 = std::max(r.y1, s.y[i] + s.radius[i]);
  }
  return r;
}

Rect contentRect(const Snapshot& s) {
  return s.box_width > 0.0 ? Rect{0.0, 0.0, s.box_width, s.box_height} : bodiesExtent(s);
}

Rect domainRect(const Camera& camera, const Snapshot& s) {
  Rect r = contentRect(s);
  const double m = camera.margin * std::max(r.x1 - r.x0, r.y1 - r.y0);
  return {r.x0 - m, r.y0 - m, r.x1 + m, r.y1 + m};
}

// A follow_width-wide view centred on the projectile, shifted (not shrunk) to stay inside
// the domain where the domain is larger than the view.
Rect followRect(const Camera& camera, const Snapshot& s, double aspect) {
  const int p = firstProjectile(s);
  if (p < 0) return domainRect(camera, s);
  const double w = camera.follow_width;
  const double h = w / aspect;
  double cx = s.x[p], cy = s.y[p];
  const Rect d = domainRect(camera, s);
  if (d.x1 - d.x0 > w) cx = std::clamp(cx, d.x0 + w / 2, d.x1 - w / 2);
  if (d.y1 - d.y0 > h) cy = std::clamp(cy, d.y0 + h / 2, d.y1 - h / 2);
  return {cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2};
}

}  // namespace

int firstProjectile(const Snapshot& snapshot) {
  for (std::size_t i = 0; i < snapshot.size(); ++i) {
    if (snapshot.kind[i] == BodyKind::kProjectile) return static_cast<int>(i);
  }
  return -1;
}

double View::pixelX(double x) const {
  return viewport_x + viewport_width / 2.0 + (x - centre_x) * pixels_per_metre;
}

double View::pixelY(double y) const {
  return viewport_y + viewport_height / 2.0 - (y - centre_y) * pixels_per_metre;
}

binding::ViewBlock View::block() const {
  binding::ViewBlock b{};
  // ndc_x = 2 px / W - 1 and, flipped, ndc_y = 2 py / H - 1 (py from the top), so row 0 of
  // the read-back buffer is the top of the picture.
  const double sx = 2.0 / image_width, sy = 2.0 / image_height;
  const double offset_x = (viewport_x + viewport_width / 2.0) * sx - 1.0;
  const double offset_y = (viewport_y + viewport_height / 2.0) * sy - 1.0;
  b.world_to_ndc[0] = static_cast<float>(pixels_per_metre * sx);
  b.world_to_ndc[1] = static_cast<float>(-pixels_per_metre * sy);
  b.world_to_ndc[2] = static_cast<float>(offset_x);
  b.world_to_ndc[3] = static_cast<float>(offset_y);
  b.pixel_to_ndc[0] = static_cast<float>(sx);
  b.pixel_to_ndc[1] = static_cast<float>(sy);
  b.pixel_to_ndc[2] = -1.0f;
  b.pixel_to_ndc[3] = -1.0f;
  b.pixels_per_metre = static_cast<float>(pixels_per_metre);
  return b;
}

View makeView(const Camera& camera, const Snapshot& snapshot, int width, int height,
              int viewport_x, int viewport_y, int viewport_width, int viewport_height) {
  View v;
  v.image_width = width;
  v.image_height = height;
  v.viewport_x = viewport_x;
  v.viewport_y = viewport_y;
  v.viewport_width = std::max(1, viewport_width);
  v.viewport_height = std::max(1, viewport_height);
  const double aspect = static_cast<double>(v.viewport_width) / v.viewport_height;
  Rect r{};
  switch (camera.mode) {
    case Camera::Mode::kAuto: {
      // Unfixed (no run's first state given): the window of this snapshot itself.
      const std::optional<WorldWindow> w = autoWindow(camera, snapshot);
      r = w ? Rect{(*w)[0], (*w)[1], (*w)[2], (*w)[3]} : domainRect(camera, snapshot);
      break;
    }
    case Camera::Mode::kDomain: r = domainRect(camera, snapshot); break;
    case Camera::Mode::kWindow:
      if (!(camera.x1 > camera.x0 && camera.y1 > camera.y0)) {
        throw InputError("camera window must have x1 > x0 and y1 > y0 [m]");
      }
      r = {camera.x0, camera.y0, camera.x1, camera.y1};
      break;
    case Camera::Mode::kFollow:
      if (!(camera.follow_width > 0.0)) throw InputError("camera follow_width must be > 0 [m]");
      r = followRect(camera, snapshot, aspect);
      break;
  }
  v.centre_x = (r.x0 + r.x1) / 2;
  v.centre_y = (r.y0 + r.y1) / 2;
  // Fit the whole rectangle: the tighter of the two directions sets the scale.
  v.pixels_per_metre = std::min(v.viewport_width / (r.x1 - r.x0), v.viewport_height / (r.y1 - r.y0));
  const Rect c = contentRect(snapshot);
  v.content_left = std::clamp(v.pixelX(c.x0), double(v.viewport_x), double(v.viewport_x + v.viewport_width));
  v.content_right = std::clamp(v.pixelX(c.x1), v.content_left, double(v.viewport_x + v.viewport_width));
  v.content_top = std::clamp(v.pixelY(c.y1), double(v.viewport_y), double(v.viewport_y + v.viewport_height));
  v.content_bottom = std::clamp(v.pixelY(c.y0), v.content_top, double(v.viewport_y + v.viewport_height));
  return v;
}

}  // namespace crater
