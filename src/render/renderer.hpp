// The renderer: draws a snapshot off-screen and hands back the picture. It reads snapshots
// and never changes the world. The GL context is made at the first render() call, so a
// Renderer that never draws costs no context.
#pragma once

#include <memory>
#include <string>

#include "core/snapshot.hpp"
#include "render/image.hpp"
#include "render/render_settings.hpp"

namespace crater {

class Renderer {
 public:
  /// Checks the settings (colour mode, colour map, size, range); throws InputError.
  explicit Renderer(RenderSettings settings);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// The snapshot as an image of settings().width x height, top row first.
  Image render(const Snapshot& snapshot);
  /// The same into an existing image (no allocation after the first frame); `parts`
  /// overrides which overlay items are drawn (the colour bar's strip stays reserved when
  /// settings().overlay.colour_bar is set, so every frame has the same scale).
  void render(const Snapshot& snapshot, Image& image);
  void render(const Snapshot& snapshot, const OverlayDef& parts, Image& image);

  /// New settings for the next frames (checked as the constructor does). The GL context is
  /// kept when the size, font and overlay use stay the same, so a viewer can change camera,
  /// colours and range per frame without making a context each time.
  void setSettings(RenderSettings settings);

  const RenderSettings& settings() const { return settings_; }
  /// The colour bar's title of the latest frame, with its unit (the photoelastic one names
  /// the fringe value and the frame's scale); empty before the first.
  const std::string& colourBarTitle() const { return colour_bar_title_; }
  bool hasContext() const { return gpu_ != nullptr; }

 private:
  struct Gpu;  // the GL context and the passes, made on first use
  Gpu& gpu();

  RenderSettings settings_;
  std::unique_ptr<Gpu> gpu_;
  std::string colour_bar_title_;
};

/// Width the colour bar strip takes on the right of a picture of this snapshot with these
/// settings [px] (0 without a colour bar). CPU only: no GL context.
int colourBarStripWidth(const RenderSettings& settings, const Snapshot& snapshot);

}  // namespace crater
