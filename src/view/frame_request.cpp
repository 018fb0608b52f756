#include "view/frame_request.hpp"

#include <vector>

#include "render/colormap.hpp"
#include "view/request_error.hpp"

namespace crater {
namespace {

const std::vector<std::string> kColourModes = {"force", "speed", "size", "photoelastic", "order"};

/// World coordinates the viewer accepts [m]: far beyond any scene, short of float trouble.
constexpr double kWorldLimit = 1.0e4;

int stateIndex(const QueryParams& params, const std::string& name, int state_count) {
  if (state_count <= 0) throw RequestError(404, "the run has no stored states yet");
  const long long index = params.integer(name, 0, 1LL << 40);
  if (index >= state_count) {
    throw RequestError(404, "no stored state " + std::to_string(index) + ": the run has " +
                                std::to_string(state_count) + " (0.." +
                                std::to_string(state_count - 1) + ")");
  }
  return static_cast<int>(index);
}

}  // namespace

FrameRequest parseFrameRequest(const QueryParams& params, int state_count) {
  FrameRequest r;
  r.state = stateIndex(params, "state", state_count);
  r.width = static_cast<int>(params.integer("width", 16, kMaxFrameSide, 640));
  r.height = static_cast<int>(params.integer("height", 16, kMaxFrameSide, 360));
  r.colour = params.choice("colour", kColourModes, "force");
  r.colormap = params.choice("colormap", Colormap::names(), "viridis");
  const std::vector<double> range = params.numbers("range", 2);
  if (!range.empty()) {
    if (!(range[1] > range[0])) {
      throw RequestError(400, "parameter 'range': the upper end must be above the lower end");
    }
    r.range = std::make_pair(range[0], range[1]);
  }
  r.force_chains = params.flag("chains", false);
  const std::vector<double> w = params.numbers("window", 4);
  if (!w.empty()) {
    for (const double v : w) {
      if (v < -kWorldLimit || v > kWorldLimit) {
        throw RequestError(400, "parameter 'window': coordinates must lie within +-1e4 m");
      }
    }
    const double width = w[2] - w[0], height = w[3] - w[1];
    if (!(width > 1.0e-7 && height > 1.0e-7)) {
      throw RequestError(400, "parameter 'window': expected x0,y0,x1,y1 [m] with x1 > x0 and "
                              "y1 > y0 (at least 0.1 um each way)");
    }
    r.window = std::array<double, 4>{w[0], w[1], w[2], w[3]};
  }
  return r;
}

PickRequest parsePickRequest(const QueryParams& params, int state_count) {
  PickRequest r;
  r.state = stateIndex(params, "state", state_count);
  if (params.has("id")) {
    r.id = static_cast<std::uint32_t>(params.integer("id", 0, 0xffffffffLL));
    return r;
  }
  r.x = params.number("x", -kWorldLimit, kWorldLimit);
  r.y = params.number("y", -kWorldLimit, kWorldLimit);
  return r;
}

MovieRequest parseMovieRequest(const QueryParams& params, int state_count) {
  MovieRequest r;
  // The look's own state index does not matter for a movie: the first state's stands in.
  r.look = parseFrameRequest(params.withDefault("state", params.text("first").value_or("0")),
                             state_count);
  if (r.look.width > kMaxMovieSide || r.look.height > kMaxMovieSide) {
    throw RequestError(400, "a movie is at most " + std::to_string(kMaxMovieSide) +
                                " px each way, asked " + std::to_string(r.look.width) + "x" +
                                std::to_string(r.look.height));
  }
  // yuv420p halves the chroma: the encoder takes even sizes only.
  r.look.width -= r.look.width % 2;
  r.look.height -= r.look.height % 2;
  r.first = stateIndex(params, "first", state_count);
  r.last = stateIndex(params, "last", state_count);
  if (r.last < r.first) {
    throw RequestError(400, "parameters 'first'..'last': last (" + std::to_string(r.last) +
                                ") is before first (" + std::to_string(r.first) + ")");
  }
  if (r.last - r.first + 1 > kMaxMovieStates) {
    throw RequestError(400, "a movie takes at most " + std::to_string(kMaxMovieStates) +
                                " states; asked " + std::to_string(r.last - r.first + 1));
  }
  r.fps = params.number("fps", 1.0, 120.0, 30.0);
  return r;
}

RenderSettings frameSettings(const FrameRequest& request) {
  RenderSettings s;
  s.width = request.width;
  s.height = request.height;
  s.colour = request.colour;
  s.colormap = request.colormap;
  s.range = request.range;
  s.force_chains = request.force_chains;
  s.overlay.colour_bar = false;
  // No window asked: the run's auto window (FrameService fixes it), as its frames show.
  s.camera.mode = Camera::Mode::kAuto;
  if (request.window) {
    s.camera.mode = Camera::Mode::kWindow;
    s.camera.x0 = (*request.window)[0];
    s.camera.y0 = (*request.window)[1];
    s.camera.x1 = (*request.window)[2];
    s.camera.y1 = (*request.window)[3];
  }
  return s;
}

std::string checkedRunFileName(const std::string& name) {
  for (const char* allowed : {"summary.json", "scene.yaml", "trajectory.csv", "energy.csv"}) {
    if (name == allowed) return name;
  }
  throw RequestError(404, "no run file '" + name.substr(0, 60) +
                              "': the viewer serves summary.json, scene.yaml, trajectory.csv "
                              "and energy.csv of the run folder only");
}

}  // namespace crater
