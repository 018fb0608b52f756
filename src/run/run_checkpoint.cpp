#include "run/run_checkpoint.hpp"

#include "core/errors.hpp"
#include "io/binary_codec.hpp"
#include "io/framed_file.hpp"
#include "io/world_state_codec.hpp"

namespace crater {
namespace {

constexpr FileFormat kCheckpointFormat{
    "CRCHKPT1", 4, "checkpoint",
    "; it cannot be resumed: start the run again (crater run RUN_DIR/scene.yaml)"};

constexpr std::uint64_t kMaxText = std::uint64_t{1} << 30;

void encodeEnergy(BinaryWriter& out, const EnergyReport& e) {
  for (double v : {e.kinetic, e.rotational, e.elastic, e.gravitational, e.dissipated_normal,
                   e.dissipated_friction, e.external_work, e.residual}) {
    out.put(v);
  }
}

EnergyReport decodeEnergy(BinaryReader& in) {
  EnergyReport e;
  for (double* v : {&e.kinetic, &e.rotational, &e.elastic, &e.gravitational, &e.dissipated_normal,
                    &e.dissipated_friction, &e.external_work, &e.residual}) {
    *v = in.get<double>();
  }
  return e;
}

void encodeTracker(BinaryWriter& out, const TrackerState& t) {
  const ProjectileOutcome& o = t.outcome;
  out.put<std::uint8_t>(o.impacted);
  out.put<std::uint8_t>(o.stopped);
  out.put(static_cast<std::uint8_t>(o.stop_criterion));
  for (double v : {o.impact_time, o.impact_x, o.impact_speed, o.surface_y, o.max_depth,
                   o.final_depth, o.final_x_offset, o.stop_time, o.rest_depth, t.slow_since,
                   t.still_since, t.still_depth, t.last_time, t.last_depth}) {
    out.put(v);
  }
  for (double v : o.depth_at) out.put(v);
}

TrackerState decodeTracker(BinaryReader& in) {
  TrackerState t;
  ProjectileOutcome& o = t.outcome;
  o.impacted = in.get<std::uint8_t>() != 0;
  o.stopped = in.get<std::uint8_t>() != 0;
  const auto criterion = in.get<std::uint8_t>();
  if (criterion > static_cast<std::uint8_t>(StopCriterion::kDepth)) throw std::out_of_range("stop criterion");
  o.stop_criterion = static_cast<StopCriterion>(criterion);
  for (double* v : {&o.impact_time, &o.impact_x, &o.impact_speed, &o.surface_y, &o.max_depth,
                    &o.final_depth, &o.final_x_offset, &o.stop_time, &o.rest_depth, &t.slow_since,
                    &t.still_since, &t.still_depth, &t.last_time, &t.last_depth}) {
    *v = in.get<double>();
  }
  for (double& v : o.depth_at) v = in.get<double>();
  return t;
}

void encodeLoop(BinaryWriter& out, const RunLoopState& l) {
  out.put(l.next_output);
  out.put(l.next_checkpoint);
  out.put(l.last_recorded_step);
  for (double v : {l.energy_scale, l.worst_residual, l.last_residual, l.wall_before_s,
                   l.loop_wall_before_s}) {
    out.put(v);
  }
  encodeEnergy(out, l.energy);
  out.put(l.resumes);
}

RunLoopState decodeLoop(BinaryReader& in) {
  RunLoopState l;
  l.next_output = in.get<std::int64_t>();
  l.next_checkpoint = in.get<std::int64_t>();
  l.last_recorded_step = in.get<std::int64_t>();
  for (double* v : {&l.energy_scale, &l.worst_residual, &l.last_residual, &l.wall_before_s,
                    &l.loop_wall_before_s}) {
    *v = in.get<double>();
  }
  l.energy = decodeEnergy(in);
  l.resumes = in.get<std::int32_t>();
  return l;
}

}  // namespace

std::filesystem::path checkpointPath(const std::filesystem::path& run_dir) {
  return run_dir / "checkpoint.bin";
}

void writeCheckpoint(const std::filesystem::path& path, const RunCheckpoint& c) {
  BinaryWriter out;
  out.putString(c.scene_yaml);
  encodeWorldState(out, c.world);
  out.putArray(c.projectile_ids);
  out.put(c.surface_y);
  out.putString(c.bed_json);
  out.put<std::uint8_t>(c.has_tracker);
  encodeTracker(out, c.tracker);
  out.put(c.outputs.trajectory_bytes);
  out.put(c.outputs.energy_bytes);
  out.put(c.outputs.states);
  out.put<std::uint64_t>(c.sinks.size());
  for (const std::string& s : c.sinks) out.putString(s);
  encodeLoop(out, c.loop);
  writeFramedFile(path, kCheckpointFormat, out.bytes());
}

std::optional<RunCheckpoint> readCheckpoint(const std::filesystem::path& path) {
  const std::optional<std::string> payload = readFramedFile(path, kCheckpointFormat);
  if (!payload) return std::nullopt;
  try {
    BinaryReader in(*payload);
    RunCheckpoint c;
    c.scene_yaml = in.getString(kMaxText);
    c.world = decodeWorldState(in);
    c.projectile_ids = in.getArray<std::uint32_t>(in.remaining() / 4);
    c.surface_y = in.get<double>();
    c.bed_json = in.getString(kMaxText);
    c.has_tracker = in.get<std::uint8_t>() != 0;
    c.tracker = decodeTracker(in);
    c.outputs.trajectory_bytes = in.get<std::uint64_t>();
    c.outputs.energy_bytes = in.get<std::uint64_t>();
    c.outputs.states = in.get<std::int32_t>();
    const auto sinks = in.get<std::uint64_t>();
    if (sinks > 64) throw std::out_of_range("sink count");
    for (std::uint64_t k = 0; k < sinks; ++k) c.sinks.push_back(in.getString(kMaxText));
    c.loop = decodeLoop(in);
    if (in.remaining() != 0) throw std::out_of_range("bytes left over");
    return c;
  } catch (const std::out_of_range& e) {
    // The checksum matched, so this is a file of another layout under the same version.
    throw InputError(path.string() + ": the checkpoint's contents do not decode (" + e.what() +
                     "): " + kCheckpointFormat.advice);
  }
}

}  // namespace crater
