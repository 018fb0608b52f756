#include "render/disk_pass.hpp"

#include <cstdint>

#include "render/gl_api.hpp"
#include "render/gl_bindings.hpp"

namespace crater {
namespace {

/// The Disk struct of disks.vert, std430.
struct DiskRecord {
  float centre[2];  ///< [m] relative to the view centre
  float radius;     ///< [m]
  std::uint8_t colour[4];
};
static_assert(sizeof(DiskRecord) == 16);

}  // namespace

void DiskPass::draw(const View& view, const Snapshot& s, const std::vector<Rgb8>& colours) {
  std::vector<DiskRecord> disks;
  disks.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind[i] == BodyKind::kProjectile) continue;
    disks.push_back({{static_cast<float>(s.x[i] - view.centre_x),
                      static_cast<float>(s.y[i] - view.centre_y)},
                     s.radius[i],
                     {colours[i][0], colours[i][1], colours[i][2], 255}});
  }
  if (disks.empty()) return;
  program_.use();
  vao_.bind();
  instances_.fillStorage(binding::kInstanceBuffer, disks);
  gl::DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(6 * disks.size()));
}

}  // namespace crater
