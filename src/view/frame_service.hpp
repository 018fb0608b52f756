// Pictures of a run's stored states for the page: one frame as PNG with the facts the page
// needs to map its pixels back to the world (time, view centre and scale, colour range), and
// a range of states as an MP4. The states are read on the caller's thread; all drawing goes
// through the one render thread (render_thread.hpp), with one Renderer kept between frames
// so that a new camera or colour costs no new GL context.
#pragma once

#include <memory>
#include <string>
#include <utility>

#include "render/image.hpp"
#include "render/renderer.hpp"
#include "view/frame_request.hpp"
#include "view/render_thread.hpp"
#include "view/run_reader.hpp"

namespace crater {

struct FrameResult {
  std::string png;
  double time = 0.0;                    ///< the state's simulated time [s]
  double centre_x = 0.0, centre_y = 0.0;  ///< world point at the picture's centre [m]
  double pixels_per_metre = 1.0;        ///< [px/m], same along x and y; y points up
  std::pair<double, double> range{0.0, 1.0};  ///< colour range in use, mode's unit
  std::string colour_label;             ///< "contact force: sum of |Fn| [N]"
};

class FrameService {
 public:
  explicit FrameService(RunReader& run);
  ~FrameService();

  FrameResult frame(const FrameRequest& request);
  /// The frame's view facts without drawing (CPU only).
  FrameResult describe(const FrameRequest& request, const Snapshot& snapshot) const;
  /// H.264 MP4 bytes of states first..last, one movie frame per state.
  std::string movie(const MovieRequest& request);
  /// The settings that draw the request, an auto camera fixed to the run's auto window
  /// (camera_window.txt's frames record, else the window of the first stored state).
  RenderSettings settingsFor(const FrameRequest& request) const;

 private:
  RunReader& run_;
  RenderThread thread_;
  // Used on the render thread only.
  std::unique_ptr<Renderer> renderer_;
  Image image_;
};

}  // namespace crater
