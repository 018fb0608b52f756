// The auto camera: the world rectangle a run's pictures show, from the run's first snapshot
// (the prepared bed, the projectile at its start), fixed for the whole run so frames do not
// jump; and its record in the run folder (camera_window.txt), so that a resumed run,
// `crater render` and `crater view` draw the window the live frames drew.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>

#include "core/snapshot.hpp"
#include "render/render_settings.hpp"

namespace crater {

/// [x0, y0, x1, y1] [m], x0 < x1 and y0 < y1.
using WorldWindow = std::array<double, 4>;

/// The auto window for a run whose first snapshot is `start`:
///   x: the grains' extent (left of the leftmost to right of the rightmost disk) and, in a
///      box, the box's width, widened to take the projectile in;
///   y: from the bottom of the lowest grain to the higher of the bed's top + splash * depth
///      (depth = top - bottom; top = the highest grain's top) and the projectile's top;
/// then camera.margin times the larger side added all round. The view widens it to the
/// picture's aspect ratio (makeView). Nothing for a snapshot without grains (explicit bodies
/// only): there is no bed to frame, and such a scene is drawn as mode domain draws it.
std::optional<WorldWindow> autoWindow(const Camera& camera, const Snapshot& start);

/// Whether the snapshot has grains (BodyKind::kGrain): a run has them from start to end.
bool hasGrains(const Snapshot& snapshot);

/// `camera` with mode kAuto turned into kWindow showing `window`, or into kDomain without a
/// window (no grains); other modes as they are.
Camera fixedCamera(Camera camera, const std::optional<WorldWindow>& window);

/// The file in a run folder that records the auto windows its frames and movie used.
std::filesystem::path cameraWindowPath(const std::filesystem::path& run_dir);

/// Writes (replacing) the record for `output` ("frames" or "movie"): one line
/// "output splash margin x0 y0 x1 y1", the numbers exact (17 significant digits).
void storeAutoWindow(const std::filesystem::path& run_dir, const std::string& output,
                     const Camera& camera, const WorldWindow& window);

/// The stored window of `output`, when the record exists and was made with this camera's
/// splash and margin; else nothing (the caller works it out from the run's first state).
std::optional<WorldWindow> storedAutoWindow(const std::filesystem::path& run_dir,
                                            const std::string& output, const Camera& camera);

/// The camera a run's stored states are drawn with: an auto camera fixed to the run's stored
/// window of `output`, or, with none stored, to the window of `first_state` (the run's
/// t = 0); other modes as they are.
Camera runCamera(const Camera& camera, const std::filesystem::path& run_dir,
                 const std::string& output, const Snapshot& first_state);

}  // namespace crater
