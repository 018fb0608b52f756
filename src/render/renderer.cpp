#include "render/renderer.hpp"

#include <optional>

#include "core/errors.hpp"
#include "render/body_colours.hpp"
#include "render/camera.hpp"
#include "render/colormap.hpp"
#include "render/disk_pass.hpp"
#include "render/force_chain_pass.hpp"
#include "render/gl_api.hpp"
#include "render/gl_bindings.hpp"
#include "render/gl_context.hpp"
#include "render/overlay_pass.hpp"
#include "render/photoelastic.hpp"
#include "render/photoelastic_pass.hpp"
#include "render/projectile_pass.hpp"
#include "render/text_atlas.hpp"
#include "render/wall_pass.hpp"

namespace crater {

// Declared in this order so the passes are destroyed before the context they live in.
struct Renderer::Gpu {
  GlContext context;
  WallPass walls;
  DiskPass disks;
  PhotoelasticPass photoelastic;
  ForceChainPass chains;
  ProjectilePass projectile;
  std::optional<OverlayPass> overlay;
  unsigned view_block = 0;  ///< uniform buffer of binding::ViewBlock

  Gpu(const RenderSettings& s) : context(s.width, s.height) {
    if (s.overlay.any()) {
      overlay.emplace(s.font.empty() ? TextAtlas::defaultFontPath() : s.font,
                      overlayFontSize(s.height));
    }
    gl::GenBuffers(1, &view_block);
    gl::checkError("creating the render passes");
  }
  ~Gpu() {
    context.makeCurrent();
    gl::DeleteBuffers(1, &view_block);
  }
};

namespace {

void checkSettings(const RenderSettings& settings) {
  if (settings.width < 1 || settings.height < 1 || settings.width > 16384 ||
      settings.height > 16384) {
    throw InputError("image size must be 1..16384 px each way, got " +
                     std::to_string(settings.width) + "x" + std::to_string(settings.height));
  }
  parseColourMode(settings.colour);  // throws on an unknown mode
  parseColourScale(settings.colour_scale);
  Colormap check(colormapFor(settings.colour, settings.colormap));
  if (settings.range && !(settings.range->second > settings.range->first)) {
    throw InputError("colour range must have its upper end above its lower end");
  }
  if (settings.fringe_value && !(*settings.fringe_value > 0.0)) {
    throw InputError("photoelastic fringe value must be > 0 [N/m]");
  }
}

}  // namespace

Renderer::Renderer(RenderSettings settings) : settings_(std::move(settings)) {
  checkSettings(settings_);
}

void Renderer::setSettings(RenderSettings settings) {
  checkSettings(settings);
  const bool same_gpu = settings.width == settings_.width &&
                        settings.height == settings_.height && settings.font == settings_.font &&
                        settings.overlay.any() == settings_.overlay.any();
  if (!same_gpu) gpu_.reset();
  settings_ = std::move(settings);
}

Renderer::~Renderer() = default;

Renderer::Gpu& Renderer::gpu() {
  if (!gpu_) gpu_ = std::make_unique<Gpu>(settings_);
  gpu_->context.makeCurrent();
  return *gpu_;
}

Image Renderer::render(const Snapshot& snapshot) {
  Image image;
  render(snapshot, settings_.overlay, image);
  return image;
}

void Renderer::render(const Snapshot& snapshot, Image& image) {
  render(snapshot, settings_.overlay, image);
}

namespace {

OverlayContent overlayContent(const RenderSettings& settings, const Snapshot& s,
                              const Colormap& colormap) {
  const ColourMode mode = parseColourMode(settings.colour);
  OverlayContent content;
  content.time = s.time;
  content.colour_label = colourBarLabel(mode, settings);
  content.range = colourRange(mode, settings, s);
  content.scale = mode == ColourMode::kPhotoelastic ? ColourScale::kLinear
                                                    : parseColourScale(settings.colour_scale);
  content.colormap = &colormap;
  if (settings.force_chains) {
    content.chain_force = settings.chain_force ? *settings.chain_force : largestNormalForce(s);
  }
  return content;
}

}  // namespace

int colourBarStripWidth(const RenderSettings& settings, const Snapshot& snapshot) {
  if (!settings.overlay.colour_bar) return 0;
  const Colormap colormap(colormapFor(settings.colour, settings.colormap));
  const TextAtlas atlas(settings.font.empty() ? TextAtlas::defaultFontPath() : settings.font,
                        overlayFontSize(settings.height));
  return colourBarStripWidth(atlas, overlayContent(settings, snapshot, colormap));
}

void Renderer::render(const Snapshot& s, const OverlayDef& parts, Image& image) {
  Gpu& g = gpu();
  const ColourMode mode = parseColourMode(settings_.colour);
  const Colormap colormap(colormapFor(settings_.colour, settings_.colormap));
  OverlayContent content = overlayContent(settings_, s, colormap);
  const int strip = settings_.overlay.colour_bar ? g.overlay->colourBarStripWidth(content) : 0;
  const int w = settings_.width, h = settings_.height;
  const View view = makeView(settings_.camera, s, w, h, 0, 0, w - strip, h);

  const binding::ViewBlock block = view.block();
  gl::BindBuffer(GL_UNIFORM_BUFFER, g.view_block);
  gl::BufferData(GL_UNIFORM_BUFFER, sizeof block, &block, GL_STREAM_DRAW);
  gl::BindBufferBase(GL_UNIFORM_BUFFER, binding::kViewBlock, g.view_block);

  const auto bg = backgroundOf(settings_);
  gl::ClearColor(bg[0] / 255.0f, bg[1] / 255.0f, bg[2] / 255.0f, 1.0f);
  gl::Clear(GL_COLOR_BUFFER_BIT);
  gl::Enable(GL_BLEND);
  // Colour blends over what is there; alpha stays 1 over the opaque background.
  gl::BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);

  // The scene stays in its viewport: a camera window narrower than the bed would otherwise
  // draw grains under the colour bar and its ticks. (GL's scissor box counts rows from the
  // bottom.)
  gl::Enable(GL_SCISSOR_TEST);
  gl::Scissor(view.viewport_x, h - view.viewport_y - view.viewport_height, view.viewport_width,
              view.viewport_height);
  g.walls.draw(view, s);
  if (mode == ColourMode::kPhotoelastic) {
    const double fringe = settings_.fringe_value ? *settings_.fringe_value
                                                 : automaticFringeValue(s);
    g.photoelastic.draw(view, s, colormap, fringe);
    content.colour_label = photoelasticLabel(s, fringe, view.pixels_per_metre);
  } else {
    g.disks.draw(view, s, bodyColours(mode, colormap, content.range, s, content.scale));
  }
  if (settings_.force_chains) g.chains.draw(view, s, content.chain_force);
  g.projectile.draw(view, s);
  gl::Disable(GL_SCISSOR_TEST);
  colour_bar_title_ = content.colour_label;
  if (g.overlay) g.overlay->draw(view, parts, content, bg);
  gl::checkError("drawing a frame");

  image.width = w;
  image.height = h;
  g.context.readPixels(image.rgba);
}

}  // namespace crater
