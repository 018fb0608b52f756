#include "render/wall_pass.hpp"

#include <algorithm>
#include <vector>

#include "render/gl_api.hpp"
#include "render/gl_bindings.hpp"

namespace crater {

WallPass::WallPass() {
  gl::GenVertexArrays(1, &vao_);
  gl::GenBuffers(1, &vertices_);
  gl::BindVertexArray(vao_);
  gl::BindBuffer(GL_ARRAY_BUFFER, vertices_);
  gl::EnableVertexAttribArray(binding::kAttrPosition);
  gl::VertexAttribPointer(binding::kAttrPosition, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float),
                          nullptr);
  gl::BindVertexArray(0);
}

WallPass::~WallPass() {
  gl::DeleteBuffers(1, &vertices_);
  gl::DeleteVertexArrays(1, &vao_);
}

void WallPass::draw(const View& view, const Snapshot& s) {
  if (!(s.box_width > 0.0 && s.box_height > 0.0)) return;
  // A band a few pixels thick (at least 3 px, 0.4 % of the view) outside the box, so grains
  // touching a wall are not hidden by it.
  const double t = std::max(3.0 / view.pixels_per_metre, 0.004 * view.worldWidth());
  const double w = s.box_width, h = s.box_height;
  std::vector<float> v;
  auto rect = [&](double x0, double y0, double x1, double y1) {
    const float a = static_cast<float>(x0 - view.centre_x), b = static_cast<float>(y0 - view.centre_y);
    const float c = static_cast<float>(x1 - view.centre_x), d = static_cast<float>(y1 - view.centre_y);
    v.insert(v.end(), {a, b, c, b, c, d, a, b, c, d, a, d});
  };
  if (s.wall_left) rect(-t, s.wall_bottom ? -t : 0.0, 0.0, s.wall_top ? h + t : h);
  if (s.wall_right) rect(w, s.wall_bottom ? -t : 0.0, w + t, s.wall_top ? h + t : h);
  if (s.wall_bottom) rect(0.0, -t, w, 0.0);
  if (s.wall_top) rect(0.0, h, w, h + t);
  if (v.empty()) return;
  program_.use();
  gl::BindVertexArray(vao_);
  gl::BindBuffer(GL_ARRAY_BUFFER, vertices_);
  gl::BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(float)), v.data(),
                 GL_STREAM_DRAW);
  gl::DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(v.size() / 2));
  gl::BindVertexArray(0);
}

}  // namespace crater
