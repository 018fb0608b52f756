// What a picture shows and how: size, colour mode and map, range, camera, overlay parts.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>

namespace crater {

/// Which part of the world the picture shows. The view keeps the image's aspect ratio: the
/// requested rectangle is centred and widened in one direction as needed.
struct Camera {
  enum class Mode {
    kAuto,    ///< the granular region at the run's start: bed, splash room, projectile (auto_camera.hpp)
    kDomain,  ///< the whole box (or, in free space, every body), with a small margin
    kWindow,  ///< the rectangle [x0, x1] x [y0, y1]
    kFollow,  ///< a view follow_width wide centred on the projectile, kept inside the box
  };
  Mode mode = Mode::kDomain;
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;  ///< window corners [m] (kWindow)
  double follow_width = 0.05;                     ///< width of the followed view [m]
  double margin = 0.02;  ///< space added around the domain, fraction of its size [-]
  /// Room kept above the bed's top for the splash (kAuto), fraction of the bed's depth [-].
  double splash = 1.0;
};

/// Which overlay items are drawn; all false draws no overlay (and loads no font).
struct OverlayDef {
  bool time = true;        ///< "t = 1.250 ms" in the top-left corner
  bool scale_bar = true;   ///< a bar of round length in mm, bottom left
  bool colour_bar = true;  ///< the colour map with its range and unit, on the right
  /// The colour bar's title over the bar; a sheet leaves it out and writes it in its
  /// header band, where it covers no panel.
  bool colour_bar_title = true;
  /// Text before the time stamp: a sheet panel's letter and caption, "(a) " [ASCII].
  std::string time_prefix;
  bool any() const { return time || scale_bar || colour_bar; }
  /// No overlay at all: the bare frame.
  static OverlayDef none() {
    return {.time = false, .scale_bar = false, .colour_bar = false, .colour_bar_title = true, .time_prefix = {}};
  }
};

struct RenderSettings {
  int width = 1920;   ///< [px]
  int height = 1080;  ///< [px]
  /// What colours a disk: "force" (sum of the disk's normal contact force magnitudes [N]),
  /// "speed" [m/s], "size" (diameter [mm]) or "photoelastic" (synthetic polariscope light
  /// intensity I/I0, see photoelastic.hpp).
  std::string colour = "force";
  /// viridis | inferno | magma | cividis | grey | auto (grey for photoelastic, else viridis)
  std::string colormap = "viridis";
  /// "linear" or "log": how values are spread over the colour map (colour_scale.hpp).
  std::string colour_scale = "linear";
  /// Colour range in the mode's unit (N, m/s, mm); absent: automatic (0..99th percentile for
  /// force, 0..max for speed, min..max for size, over the grains of the snapshot; see
  /// automaticRange). Photoelastic is always 0..1.
  std::optional<std::pair<double, double>> range;
  /// `range` holds automatic ranges fixed by the caller (a sheet's widest over its panels),
  /// so the colour bar still says where an automatic range ends.
  bool range_is_automatic = false;
  /// Contact segments between centres, wider and darker with the normal force.
  bool force_chains = false;
  /// Force that gives the widest, darkest chain [N]; absent: the snapshot's largest.
  std::optional<double> chain_force;
  /// Photoelastic fringe value f_sigma [N/m] (the disk thickness cancels, see
  /// photoelastic.hpp); absent: one fringe at the centre of a disk loaded diametrically by
  /// the 95th percentile contact force of the state drawn.
  std::optional<double> fringe_value;
  Camera camera;
  OverlayDef overlay;
  /// Absent: white, and black for photoelastic (a dark-field polariscope's background).
  std::optional<std::array<std::uint8_t, 3>> background;
  std::string font;  ///< TrueType font for the overlay; empty: DejaVu Sans (fonts-dejavu-core)
};

/// The background in use: settings.background, else white, or black for photoelastic.
inline std::array<std::uint8_t, 3> backgroundOf(const RenderSettings& settings) {
  if (settings.background) return *settings.background;
  if (settings.colour == "photoelastic") return {0, 0, 0};
  return {255, 255, 255};
}

}  // namespace crater
