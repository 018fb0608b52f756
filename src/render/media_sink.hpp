// The sink the engine feeds while a run goes: PNG frames into RUN_DIR/frames/ and an H.264
// movie into RUN_DIR/movie.mp4, each at its own interval of simulated time.
#pragma once

#include <filesystem>
#include <memory>

#include "core/snapshot_sink.hpp"
#include "render/render_settings.hpp"
#include "scene/scene_def.hpp"

namespace crater {

/// Frames (output.frames: frames/frame_00000.png, frame k at about k * frames.interval) and
/// the movie (output.movie: one movie frame per movie.interval, default frames.interval,
/// played at movie.fps). nullptr when neither is present, so such a run creates no GL context
/// and no encoder. Contexts and encoders are otherwise made at the first snapshot.
/// `style` gives what OutputDef does not hold (colour map, camera, chains, overlay); its size
/// and colour mode are replaced by the frames' and the movie's own. Throws InputError for bad
/// settings (an odd movie size, a non-positive interval, an unknown colour mode).
std::unique_ptr<SnapshotSink> makeMediaSink(const OutputDef& output,
                                            const std::filesystem::path& run_dir,
                                            const RenderSettings& style = {});

}  // namespace crater
