#include "render/force_chain_pass.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

#include "render/gl_api.hpp"
#include "render/gl_bindings.hpp"

namespace crater {
namespace {

/// The Chain struct of force_chains.vert, std430 (a vec4 member aligns it to 16 bytes).
struct ChainRecord {
  float segment[4];  ///< x0, y0, x1, y1 [m] relative to the view centre
  float width;       ///< [m]
  std::uint8_t colour[4];
  float padding[2];
};
static_assert(sizeof(ChainRecord) == 32);

// Width as a fraction of the smaller radius, and grey level and opacity, for f = F / F_ref:
// a weak contact is a thin light-grey line, the strongest a black bar half a radius wide.
constexpr double kMinWidth = 0.08, kMaxWidth = 0.5;  // [radii]
constexpr double kWeakGrey = 0.72, kWeakAlpha = 0.55;

}  // namespace

double largestNormalForce(const Snapshot& s) {
  double largest = 0.0;
  for (const SnapshotContact& c : s.contacts) largest = std::max(largest, double{c.normal_force});
  return largest;
}

void ForceChainPass::draw(const View& view, const Snapshot& s, double reference_force) {
  if (!(reference_force > 0.0)) return;
  const std::size_t n = s.size();
  std::vector<ChainRecord> chains;
  chains.reserve(s.contacts.size());
  for (const SnapshotContact& c : s.contacts) {
    if (!(c.normal_force > 0.0f) || c.i < 0 || static_cast<std::size_t>(c.i) >= n) continue;
    const std::size_t i = static_cast<std::size_t>(c.i);
    double x1 = s.x[i], y1 = s.y[i];
    double radius = s.radius[i];
    if (c.j >= 0 && static_cast<std::size_t>(c.j) < n) {
      const std::size_t j = static_cast<std::size_t>(c.j);
      x1 = s.x[j];
      y1 = s.y[j];
      radius = std::min(radius, double{s.radius[j]});
    } else if (c.j == -1) {
      x1 = 0.0;
    } else if (c.j == -2) {
      x1 = s.box_width;
    } else if (c.j == -3) {
      y1 = 0.0;
    } else if (c.j == -4) {
      y1 = s.box_height;
    } else {
      continue;
    }
    const double f = std::min(1.0, c.normal_force / reference_force);
    const double grey = kWeakGrey * (1.0 - f);
    const auto level = static_cast<std::uint8_t>(255.0 * grey + 0.5);
    const auto alpha = static_cast<std::uint8_t>(255.0 * (kWeakAlpha + (1.0 - kWeakAlpha) * f) + 0.5);
    chains.push_back({{static_cast<float>(s.x[i] - view.centre_x),
                       static_cast<float>(s.y[i] - view.centre_y),
                       static_cast<float>(x1 - view.centre_x), static_cast<float>(y1 - view.centre_y)},
                      static_cast<float>((kMinWidth + (kMaxWidth - kMinWidth) * f) * radius),
                      {level, level, level, alpha},
                      {0.0f, 0.0f}});
  }
  if (chains.empty()) return;
  program_.use();
  vao_.bind();
  instances_.fillStorage(binding::kInstanceBuffer, chains);
  gl::DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(6 * chains.size()));
}

}  // namespace crater
