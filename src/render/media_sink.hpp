// The sink the engine feeds while a run goes: PNG frames into RUN_DIR/frames/ and an H.264
// movie into RUN_DIR/movie.mp4, each at its own interval of simulated time.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>

#include "core/snapshot_sink.hpp"
#include "render/render_settings.hpp"
#include "scene/scene_def.hpp"

namespace crater {

/// The RenderSettings of the frames (size, colour mode, colour map, force chains, camera);
/// what FramesDef does not hold (overlay, background, font, ranges, camera margin) is taken
/// from `style`. Also the look of `crater render --sheet` panels.
RenderSettings frameSettings(const FramesDef& frames, const RenderSettings& style = {});
/// The same for the movie.
RenderSettings movieSettings(const MovieDef& movie, const RenderSettings& style = {});

/// Frames (output.frames: frames/frame_00000.png, frame k at about k * frames.interval) and
/// the movie (output.movie: one movie frame per movie.interval, default frames.interval,
/// played at movie.fps). nullptr when neither is present, so such a run creates no GL context
/// and no encoder. Contexts and encoders are otherwise made at the first snapshot.
/// `style` gives what OutputDef does not hold (overlay, background, font, ranges); size, colour
/// mode, colour map, force chains and camera are the frames' and the movie's own. Throws InputError for bad
/// settings (an odd movie size, a non-positive interval, an unknown colour mode).
/// `early` [s]: a snapshot up to this long before a due time counts as taken at it. A run
/// hands the sink snapshots at or after nextTime() and leaves it 0; `crater render` feeds
/// stored states, which a run takes at the step nearest each output time, and passes half
/// their spacing, so each frame is drawn from the stored state nearest its time.
/// An auto camera (camera.mode auto) is fixed at the first snapshot to the window of the run's
/// first state (auto_camera.hpp): a run works it out and stores it in run_dir's
/// camera_window.txt, and reads it back when resumed; `crater render` passes the run folder as
/// `window_source` and reads it from there (or, with no record there, works it out from the
/// first stored state, the run's t = 0).
std::unique_ptr<SnapshotSink> makeMediaSink(
    const OutputDef& output, const std::filesystem::path& run_dir,
    const RenderSettings& style = {}, double early = 0.0,
    std::optional<std::filesystem::path> window_source = std::nullopt);

}  // namespace crater
