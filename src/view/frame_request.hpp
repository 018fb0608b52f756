// What the page asks of the server, read and checked from the query: a frame (which stored
// state, canvas size, colours, range, force chains, view window), a pick (a point on a
// state) and a movie (a range of states). Everything here is checked before any state is
// read or anything drawn, so a bad request costs nothing and gets a 400 with its reason.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>

#include "render/render_settings.hpp"
#include "view/query_params.hpp"

namespace crater {

/// Largest frame the viewer draws, each way [px]: a 4K screen at full resolution.
inline constexpr int kMaxFrameSide = 4096;
/// Largest movie the viewer encodes, each way [px], and the most states in one movie.
inline constexpr int kMaxMovieSide = 1920;
inline constexpr int kMaxMovieStates = 5000;

struct FrameRequest {
  int state = 0;                 ///< index into the run's stored states
  int width = 640, height = 360; ///< [px]
  std::string colour = "force";  ///< force | speed | size | photoelastic
  std::string colormap = "viridis";
  std::optional<std::pair<double, double>> range;  ///< colour range in the mode's unit
  bool force_chains = false;
  /// The world rectangle x0, y0, x1, y1 [m] to show (widened to the canvas's aspect);
  /// absent: the whole box.
  std::optional<std::array<double, 4>> window;
};

struct PickRequest {
  int state = 0;
  double x = 0.0, y = 0.0;  ///< the clicked point in world coordinates [m]
  /// Instead of a point: the body with this stable id (a picked disk followed in time).
  std::optional<std::uint32_t> id;
};

struct MovieRequest {
  FrameRequest look;        ///< colours, window and size (made even) of every frame
  int first = 0, last = 0;  ///< stored states first..last, both included
  double fps = 30.0;        ///< [1/s]
};

/// Reads a frame request for a run of `state_count` stored states (state 0..count-1).
FrameRequest parseFrameRequest(const QueryParams& params, int state_count);
PickRequest parsePickRequest(const QueryParams& params, int state_count);
MovieRequest parseMovieRequest(const QueryParams& params, int state_count);

/// The render settings that draw the request: the camera window asked, else auto (the
/// run's auto window, fixed by FrameService); the time and scale
/// bar drawn in the picture, the colour bar left to the page (so the picture's viewport is
/// the whole canvas and the page can map its pixels to world coordinates).
RenderSettings frameSettings(const FrameRequest& request);

/// A run file the page may fetch by name (summary.json, scene.yaml, trajectory.csv,
/// energy.csv); anything else, a path above all, is a 404. Returns the name.
std::string checkedRunFileName(const std::string& name);

}  // namespace crater
