#include "render/projectile_pass.hpp"

#include <vector>

#include "render/gl_api.hpp"
#include "render/gl_bindings.hpp"

namespace crater {
namespace {

/// The Projectile struct of projectile.vert, std430.
struct ProjectileRecord {
  float centre[2];  ///< [m] relative to the view centre
  float radius;     ///< [m]
  float angle;      ///< [rad]
};
static_assert(sizeof(ProjectileRecord) == 16);

}  // namespace

void ProjectilePass::draw(const View& view, const Snapshot& s) {
  std::vector<ProjectileRecord> projectiles;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind[i] != BodyKind::kProjectile) continue;
    const float angle = i < s.angle.size() ? s.angle[i] : 0.0f;
    projectiles.push_back({{static_cast<float>(s.x[i] - view.centre_x),
                            static_cast<float>(s.y[i] - view.centre_y)},
                           s.radius[i], angle});
  }
  if (projectiles.empty()) return;
  program_.use();
  vao_.bind();
  instances_.fillStorage(binding::kInstanceBuffer, projectiles);
  gl::DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(6 * projectiles.size()));
}

}  // namespace crater
