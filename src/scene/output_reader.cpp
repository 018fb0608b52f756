// Reading the `output:` section: the run's tables and stored states, checkpoints, frames,
// the movie and the figure sheet, with their image sizes, colours and cameras. The section's
// keys are listed once here.
#include "scene/output_reader.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "scene/number_text.hpp"

namespace crater {

namespace {

const Keys kOutputKeys{"interval", "states", "frames", "movie", "checkpoint", "sheet"};
const Keys kSheetKeys{"title"};
const Keys kCheckpointKeys{"interval", "wall_interval"};
const Keys kFramesKeys{"interval",     "width",        "height",       "colour", "colormap",
                       "colour_scale", "force_chains", "fringe_value", "camera"};
const Keys kMovieKeys{"fps",          "width",        "height",       "interval", "colour",
                      "colormap",     "colour_scale", "force_chains", "fringe_value", "camera"};
const Keys kCameraKeys{"mode", "window", "width", "splash"};

const Keys kColours{"force", "speed", "size", "photoelastic", "order"};
const Keys kColormaps{"viridis", "inferno", "magma", "cividis", "grey", "auto"};
const Keys kCameraModes{"auto", "domain", "window", "follow"};
const Keys kColourScales{"linear", "log"};

constexpr std::int64_t kMaxImageSize = 8192;    // px, per side

/// Encoders and PNG writers take even sizes; 8192 bounds the memory of one frame.
void readImageSize(const MapReader& map, std::string_view key, int& out) {
  const auto ref = map.get(key);
  if (!ref) return;
  const YAML::Node& node = ref->node();
  const auto value =
      node.IsScalar() && node.Tag() != "!" ? parseInteger(node.Scalar()) : std::nullopt;
  if (!value || *value <= 0 || *value > kMaxImageSize || *value % 2 != 0) {
    ref->fail("must be a positive even integer up to 8192 [px], got " +
              (node.IsScalar() ? node.Scalar() : ref->given()));
  }
  out = static_cast<int>(*value);
}

/// camera: {mode, window: [x0, y0, x1, y1], width, splash}; mode window needs a proper rectangle.
CameraDef readCamera(const NodeRef& ref) {
  CameraDef c;
  const MapReader map(ref, kCameraKeys);
  map.choice("mode", c.mode, kCameraModes);
  if (const auto window = map.get("window")) {
    const std::vector<double> w = readNumberList(*window, Bound::any());
    const std::string rule = "must be [x0, y0, x1, y1] [m] with x0 < x1 and y0 < y1, got ";
    if (w.size() != 4) window->fail(rule + window->given());
    if (!(w[0] < w[2]) || !(w[1] < w[3])) {
      window->fail(rule + "[" + formatNumber(w[0]) + ", " + formatNumber(w[1]) + ", " +
                   formatNumber(w[2]) + ", " + formatNumber(w[3]) + "]");
    }
    c.window = std::array<double, 4>{w[0], w[1], w[2], w[3]};
  }
  map.number("width", c.width, Bound::positive());
  map.number("splash", c.splash, Bound::nonNegative());
  if (c.mode == "window" && !c.window) {
    ref.fail("mode window needs window: [x0, y0, x1, y1] [m]");
  }
  return c;
}

/// The look both frames and movie have: colour map and scale, force chains, camera.
template <class Def>
void readLook(const MapReader& map, Def& def) {
  map.choice("colormap", def.colormap, kColormaps);
  map.choice("colour_scale", def.colour_scale, kColourScales);
  map.flag("force_chains", def.force_chains);
  map.optionalNumber("fringe_value", def.fringe_value, Bound::positive());
  if (const auto camera = map.get("camera")) def.camera = readCamera(*camera);
}

FramesDef readFrames(const NodeRef& ref) {
  FramesDef f;
  const MapReader map(ref, kFramesKeys);
  f.present = true;
  map.number("interval", f.interval, Bound::positive());
  readImageSize(map, "width", f.width);
  readImageSize(map, "height", f.height);
  map.choice("colour", f.colour, kColours);
  readLook(map, f);
  return f;
}

MovieDef readMovie(const NodeRef& ref) {
  MovieDef m;
  const MapReader map(ref, kMovieKeys);
  m.present = true;
  map.number("fps", m.fps, Bound::positive());
  readImageSize(map, "width", m.width);
  readImageSize(map, "height", m.height);
  map.optionalNumber("interval", m.interval, Bound::positive());
  map.choice("colour", m.colour, kColours);
  readLook(map, m);
  return m;
}

}  // namespace

OutputDef readOutput(const NodeRef& ref) {
  OutputDef o;
  const MapReader map(ref, kOutputKeys);
  map.number("interval", o.interval, Bound::positive());
  map.flag("states", o.states);
  if (const auto checkpoint = map.get("checkpoint")) {
    const MapReader c(*checkpoint, kCheckpointKeys);
    c.number("interval", o.checkpoint.interval, Bound::nonNegative());
    c.number("wall_interval", o.checkpoint.wall_interval, Bound::nonNegative());
  }
  if (const auto frames = map.get("frames")) o.frames = readFrames(*frames);
  if (const auto movie = map.get("movie")) o.movie = readMovie(*movie);
  if (const auto sheet = map.get("sheet")) {
    const MapReader s(*sheet, kSheetKeys);
    if (const auto title = s.get("title")) o.sheet.title = readText(*title);
  }
  return o;
}

}  // namespace crater
