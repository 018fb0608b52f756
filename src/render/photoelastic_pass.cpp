#include "render/photoelastic_pass.hpp"

#include <cstdint>
#include <vector>

#include "render/gl_api.hpp"
#include "render/gl_bindings.hpp"
#include "render/photoelastic.hpp"

namespace crater {
namespace {

/// The Disk struct of photoelastic.vert, std430 (8-byte aligned: 24 bytes).
struct DiskRecord {
  float centre[2];  ///< [m] relative to the view centre
  float radius;     ///< [m]
  std::int32_t first, count;  ///< loads in the contact buffer
  std::int32_t padding;
};
static_assert(sizeof(DiskRecord) == 24);

}  // namespace

PhotoelasticPass::PhotoelasticPass() { gl::GenTextures(1, &colormap_); }

PhotoelasticPass::~PhotoelasticPass() { gl::DeleteTextures(1, &colormap_); }

void PhotoelasticPass::draw(const View& view, const Snapshot& s, const Colormap& colormap,
                            double fringe_value) {
  if (colormap.name() != colormap_name_) {
    std::vector<std::uint8_t> texels(Colormap::kEntries * 4);
    for (int i = 0; i < Colormap::kEntries; ++i) {
      const Rgb8 c = colormap.entry(i);
      for (int k = 0; k < 3; ++k) texels[static_cast<std::size_t>(i * 4 + k)] = c[k];
      texels[static_cast<std::size_t>(i * 4 + 3)] = 255;
    }
    gl::ActiveTexture(GL_TEXTURE0 + binding::kColormapUnit);
    gl::BindTexture(GL_TEXTURE_2D, colormap_);
    gl::TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, Colormap::kEntries, 1, 0, GL_RGBA,
                   GL_UNSIGNED_BYTE, texels.data());
    gl::TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl::TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    colormap_name_ = colormap.name();
  }
  const DiskLoads loads = gatherDiskLoads(s);
  std::vector<DiskRecord> disks;
  disks.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind[i] == BodyKind::kProjectile) continue;
    disks.push_back({{static_cast<float>(s.x[i] - view.centre_x),
                      static_cast<float>(s.y[i] - view.centre_y)},
                     s.radius[i],
                     loads.first[i], loads.count[i], 0});
  }
  if (disks.empty()) return;
  // An empty storage buffer is not allowed to be bound; keep one dummy load.
  std::vector<ContactLoad> data = loads.loads;
  if (data.empty()) data.push_back({});
  loads_.fillStorage(binding::kContactBuffer, data);
  gl::ActiveTexture(GL_TEXTURE0 + binding::kColormapUnit);
  gl::BindTexture(GL_TEXTURE_2D, colormap_);

  program_.use();
  gl::Uniform1f(binding::kUniformFringeValue, static_cast<float>(fringe_value));
  vao_.bind();
  instances_.fillStorage(binding::kInstanceBuffer, disks);
  gl::DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(6 * disks.size()));
}

}  // namespace crater
