// Render pass: the overlay, drawn in pixels over the scene: time stamp (top left), scale bar
// in mm (bottom left), colour bar with its range, ticks and unit (a strip on the right), and
// the force-chain scale (under the time stamp) with the colour bar when chains are drawn.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "render/camera.hpp"
#include "render/colormap.hpp"
#include "render/colour_scale.hpp"
#include "render/render_settings.hpp"
#include "render/shader_program.hpp"
#include "render/text_atlas.hpp"

namespace crater {

/// What the overlay says about one frame.
struct OverlayContent {
  double time = 0.0;                 ///< [s]
  std::string colour_label;          ///< the colour bar's title, with its unit
  std::pair<double, double> range{0.0, 1.0};  ///< in the label's unit
  ColourScale scale = ColourScale::kLinear;   ///< how the bar's values are spaced
  const Colormap* colormap = nullptr;
  double chain_force = 0.0;          ///< [N] the widest chain; 0 = no chains drawn
};

/// The em size of overlay text for an image this tall [px].
int overlayFontSize(int image_height);

/// Width of the strip on the right that the colour bar needs for this content [px].
int colourBarStripWidth(const TextAtlas& atlas, const OverlayContent& content);

class OverlayPass {
 public:
  OverlayPass(const std::string& font_path, int font_size);
  ~OverlayPass();
  OverlayPass(const OverlayPass&) = delete;
  OverlayPass& operator=(const OverlayPass&) = delete;

  int colourBarStripWidth(const OverlayContent& content) const {
    return crater::colourBarStripWidth(atlas_, content);
  }

  void draw(const View& view, const OverlayDef& parts, const OverlayContent& content,
            std::array<std::uint8_t, 3> background);

 private:
  struct Vertex {
    float position[2];  ///< [px]
    float texel[2];     ///< atlas texel, or -1 for a solid fill
    std::uint8_t colour[4];
  };
  using Rgba = std::array<std::uint8_t, 4>;

  void addRect(double x0, double y0, double x1, double y1, Rgba colour);
  /// Text with its baseline at y, starting at x (all rounded to whole pixels).
  void addText(double x, double baseline, const std::string& text, Rgba colour);
  void addTimeStamp(const View& view, const OverlayDef& parts, const OverlayContent& content,
                    Rgba ink, Rgba box);
  void addScaleBar(const View& view, Rgba ink, Rgba box);
  /// The bar with its ticks, and its title over it when `titled`.
  void addColourBar(const View& view, const OverlayContent& content, bool titled, Rgba ink, Rgba box);
  void addChainLegend(const View& view, const OverlayContent& content, Rgba ink, Rgba box);

  TextAtlas atlas_;
  ShaderProgram program_{"overlay"};
  unsigned vao_ = 0;
  unsigned vertices_ = 0;
  unsigned texture_ = 0;
  std::vector<Vertex> batch_;
  double time_right_ = 0.0;  ///< right end of the time stamp's box, 0 when none [px]
  double legend_top_ = 0.0;  ///< top of the chain legend's box, below what is above it [px]
};

/// Round tick values covering [low, high], about `count` intervals (1, 2 or 5 times 10^k).
std::vector<double> niceTicks(double low, double high, int count);

/// "0.02", "1.5", "2e+03": a tick value, short.
std::string formatTick(double value);

}  // namespace crater
