// A bed's settling, checkpointed. A 60,000-grain bed takes a quarter of an hour to settle;
// an interrupted preparation (Ctrl-C, a stopped sweep, a killed job) continues from its
// latest checkpoint instead of from the deposit, and gives the bed bit for bit as an
// uninterrupted preparation would.
//
// The file sits beside the cached bed (bed-HASH.settling beside bed-HASH.bin), framed
// (magic "CRSETL01", version, checksum) and written atomically; it holds the key of the bed
// it prepares, so that it never continues another bed, and is removed once the bed is cached.
// It is written every kSaveEvery_s of wall time and when the progress report throws (the
// interrupt), always between two blocks of steps.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "bed/bed_preparation.hpp"
#include "core/world.hpp"
#include "core/world_state.hpp"

namespace crater {

/// The stages of preparation (bed_preparation.cpp, bed_levelling.cpp).
enum class SettleStage : std::uint8_t { kSoft, kRamp, kFinalRest, kLevelRest };

/// What preparation changes in the world's configuration as it goes: k_n, k_t, the Hertz
/// modulus and the Mindlin stiffness of the body and wall laws (World::scaleStiffness), the
/// fixed step dt and the background damping (World::setBackgroundDamping).
using SettleSettings = std::array<double, 10>;
SettleSettings settingsOf(const WorldConfig& config);
void applySettings(const SettleSettings& settings, WorldConfig& config);

struct SettleCheckpoint {
  std::string key;                   ///< bedCacheKey of the bed being prepared
  SettleStage stage = SettleStage::kSoft;
  double stage_start = 0.0;          ///< world time at which the stage began [s]
  std::int64_t soft_steps = 0;       ///< of the soft stage, once it is over
  std::int64_t ramp_steps = 0;       ///< of the stiffening ramp, once it is over
  double wall_before_s = 0.0;        ///< wall time of the settling so far [s]
  SettleSettings settings{};
  WorldState world;
};

/// bed-HASH.settling for the cached bed bed-HASH.bin.
std::filesystem::path settleCheckpointPath(const std::filesystem::path& bed_file);

/// Writes atomically; throws std::runtime_error naming the file when it cannot.
void writeSettleCheckpoint(const std::filesystem::path& path, const SettleCheckpoint& checkpoint);

/// The checkpoint in `path` of the bed keyed `key`; nullopt when there is none or it belongs
/// to another bed. Throws InputError for a file that is corrupt or of another version.
std::optional<SettleCheckpoint> readSettleCheckpoint(const std::filesystem::path& path,
                                                     const std::string& key);

/// Keeps one preparation's checkpoint: the book-keeping it stores (stage, stage_start,
/// soft_steps, ramp_steps) is set by the preparation in `mark`; progress() is the callback
/// to settle with, which passes every report on and saves when due.
class SettleRecorder {
 public:
  /// `file` empty: records nothing (bed.cache: false) and only passes reports on.
  SettleRecorder(std::filesystem::path file, std::string key, const SettleProgress& progress);
  SettleRecorder(const SettleRecorder&) = delete;  // progress() refers to this recorder
  SettleRecorder& operator=(const SettleRecorder&) = delete;

  /// The checkpoint to continue from; nullopt: start from the deposit.
  const std::optional<SettleCheckpoint>& resumed() const { return resumed_; }

  /// The world whose state the saves store, with the configuration it steps under.
  void watch(const World& world) { world_ = &world; }

  /// Passes a report on, saving first when kSaveEvery_s has passed since the last save, and
  /// before rethrowing when the report throws.
  const SettleProgress& progress() const { return callback_; }

  /// Wall time of the settling, earlier sessions included [s].
  double wallSeconds() const;

  static constexpr double kSaveEvery_s = 120.0;
  SettleCheckpoint mark;  ///< stage, stage_start, soft_steps and ramp_steps of the next save

 private:
  void save();

  std::filesystem::path file_;
  std::optional<SettleCheckpoint> resumed_;
  const World* world_ = nullptr;
  const SettleProgress& report_;
  SettleProgress callback_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_save_ = start_;
};

}  // namespace crater
