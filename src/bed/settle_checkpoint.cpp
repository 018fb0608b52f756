#include "bed/settle_checkpoint.hpp"

#include <stdexcept>
#include <utility>

#include "core/errors.hpp"
#include "io/binary_codec.hpp"
#include "io/framed_file.hpp"
#include "io/world_state_codec.hpp"

namespace crater {
namespace {

constexpr FileFormat kSettleFormat{
    "CRSETL01", 1, "bed settling checkpoint",
    " (delete it to prepare the bed from its deposit again)"};

constexpr std::uint64_t kMaxKey = std::uint64_t{1} << 20;

}  // namespace

SettleSettings settingsOf(const WorldConfig& c) {
  const ContactLaw& b = c.body_law;
  const ContactLaw& w = c.wall_law;
  return {b.kn, b.kt, b.hertz_modulus, b.mindlin, w.kn, w.kt, w.hertz_modulus, w.mindlin, c.dt,
          c.background_damping};
}

void applySettings(const SettleSettings& s, WorldConfig& c) {
  ContactLaw& b = c.body_law;
  ContactLaw& w = c.wall_law;
  std::tie(b.kn, b.kt, b.hertz_modulus, b.mindlin) = std::tie(s[0], s[1], s[2], s[3]);
  std::tie(w.kn, w.kt, w.hertz_modulus, w.mindlin) = std::tie(s[4], s[5], s[6], s[7]);
  c.dt = s[8];
  c.background_damping = s[9];
}

std::filesystem::path settleCheckpointPath(const std::filesystem::path& bed_file) {
  std::filesystem::path path = bed_file;
  return path.replace_extension(".settling");
}

void writeSettleCheckpoint(const std::filesystem::path& path, const SettleCheckpoint& c) {
  BinaryWriter out;
  out.putString(c.key);
  out.put(static_cast<std::uint8_t>(c.stage));
  out.put(c.stage_start);
  out.put(c.soft_steps);
  out.put(c.ramp_steps);
  out.put(c.wall_before_s);
  for (double v : c.settings) out.put(v);
  encodeWorldState(out, c.world);
  writeFramedFile(path, kSettleFormat, out.bytes());
}

std::optional<SettleCheckpoint> readSettleCheckpoint(const std::filesystem::path& path,
                                                     const std::string& key) {
  const std::optional<std::string> payload = readFramedFile(path, kSettleFormat);
  if (!payload) return std::nullopt;
  try {
    BinaryReader in(*payload);
    SettleCheckpoint c;
    c.key = in.getString(kMaxKey);
    if (c.key != key) return std::nullopt;
    const auto stage = in.get<std::uint8_t>();
    if (stage > static_cast<std::uint8_t>(SettleStage::kLevelRest)) throw std::out_of_range("stage");
    c.stage = static_cast<SettleStage>(stage);
    c.stage_start = in.get<double>();
    c.soft_steps = in.get<std::int64_t>();
    c.ramp_steps = in.get<std::int64_t>();
    c.wall_before_s = in.get<double>();
    for (double& v : c.settings) v = in.get<double>();
    c.world = decodeWorldState(in);
    if (in.remaining() != 0) throw std::out_of_range("bytes left over");
    return c;
  } catch (const std::out_of_range& e) {
    // The checksum matched, so this is a file of another layout under the same version.
    throw InputError(path.string() + ": the bed settling checkpoint's contents do not decode (" +
                     e.what() + ")" + kSettleFormat.advice);
  }
}

SettleRecorder::SettleRecorder(std::filesystem::path file, std::string key,
                               const SettleProgress& progress)
    : file_(std::move(file)), report_(progress) {
  mark.key = std::move(key);
  if (!file_.empty()) resumed_ = readSettleCheckpoint(file_, mark.key);
  if (resumed_) {
    mark = *resumed_;
    mark.world = {};  // the world restores from resumed(); saves take it from the world
  }
  callback_ = [this](double t, double ratio) {
    if (!file_.empty() && std::chrono::steady_clock::now() - last_save_ >=
                              std::chrono::duration<double>(kSaveEvery_s)) {
      save();
    }
    if (!report_) return;
    try {
      report_(t, ratio);
    } catch (...) {
      if (!file_.empty()) save();
      throw;
    }
  };
}

double SettleRecorder::wallSeconds() const {
  return mark.wall_before_s +
         std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void SettleRecorder::save() {
  if (!world_) return;
  SettleCheckpoint c = mark;
  c.wall_before_s = wallSeconds();
  c.settings = settingsOf(world_->config());
  c.world = world_->exportState();
  writeSettleCheckpoint(file_, c);
  last_save_ = std::chrono::steady_clock::now();
}

}  // namespace crater
