#include "io/state_store.hpp"

#include <algorithm>
#include <cstdio>

#include "core/errors.hpp"
#include "io/framed_file.hpp"
#include "io/binary_codec.hpp"

namespace crater {
namespace {

const FileFormat kStateFormat{"CRSTATE1", 1, "stored state", ""};
constexpr std::uint64_t kMaxBodies = 1ull << 32;

}  // namespace

std::filesystem::path statePath(const std::filesystem::path& run_dir, int index) {
  char name[32];
  std::snprintf(name, sizeof name, "state_%05d.bin", index);
  return run_dir / "states" / name;
}

void writeState(const std::filesystem::path& path, const Snapshot& s) {
  BinaryWriter w;
  w.put(s.time);
  w.put(s.box_width);
  w.put(s.box_height);
  const std::uint8_t walls = static_cast<std::uint8_t>(s.wall_left | (s.wall_right << 1) |
                                                       (s.wall_bottom << 2) | (s.wall_top << 3));
  w.put(walls);
  w.put(s.thickness);
  w.put(s.kn);
  w.putArray(s.id);
  w.putArray(s.kind);
  w.putArray(s.x);
  w.putArray(s.y);
  w.putArray(s.vx);
  w.putArray(s.vy);
  w.putArray(s.omega);
  w.putArray(s.angle);
  w.putArray(s.radius);
  w.putArray(s.contact_force);
  w.putArray(s.contacts);
  writeFramedFile(path, kStateFormat, w.bytes());
}

Snapshot readState(const std::filesystem::path& path) {
  const std::optional<std::string> payload = readFramedFile(path, kStateFormat);
  if (!payload) throw InputError(path.string() + ": cannot open stored state");
  Snapshot s;
  try {
    BinaryReader r(*payload);
    s.time = r.get<double>();
    s.box_width = r.get<double>();
    s.box_height = r.get<double>();
    const auto walls = r.get<std::uint8_t>();
    s.wall_left = walls & 1;
    s.wall_right = walls & 2;
    s.wall_bottom = walls & 4;
    s.wall_top = walls & 8;
    s.thickness = r.get<double>();
    s.kn = r.get<double>();
    s.id = r.getArray<std::uint32_t>(kMaxBodies);
    s.kind = r.getArray<BodyKind>(kMaxBodies);
    s.x = r.getArray<double>(kMaxBodies);
    s.y = r.getArray<double>(kMaxBodies);
    s.vx = r.getArray<float>(kMaxBodies);
    s.vy = r.getArray<float>(kMaxBodies);
    s.omega = r.getArray<float>(kMaxBodies);
    s.angle = r.getArray<float>(kMaxBodies);
    s.radius = r.getArray<float>(kMaxBodies);
    s.contact_force = r.getArray<float>(kMaxBodies);
    s.contacts = r.getArray<SnapshotContact>(16 * kMaxBodies);
  } catch (const std::out_of_range&) {
    throw InputError(path.string() + ": stored state is truncated");
  }
  const std::size_t n = s.x.size();
  for (std::size_t len : {s.id.size(), s.kind.size(), s.y.size(), s.vx.size(), s.vy.size(),
                          s.omega.size(), s.angle.size(), s.radius.size(), s.contact_force.size()}) {
    if (len != n) throw InputError(path.string() + ": stored state arrays disagree in length");
  }
  for (const SnapshotContact& c : s.contacts) {
    if (c.i < 0 || static_cast<std::size_t>(c.i) >= n || c.j < -4 || c.j >= static_cast<std::int32_t>(n)) {
      throw InputError(path.string() + ": stored state has a contact with a bad index");
    }
  }
  return s;
}

std::vector<std::filesystem::path> listStates(const std::filesystem::path& run_dir) {
  std::vector<std::filesystem::path> files;
  const auto dir = run_dir / "states";
  if (!std::filesystem::is_directory(dir)) return files;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("state_", 0) == 0 && entry.path().extension() == ".bin") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace crater
