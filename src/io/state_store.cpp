#include "io/state_store.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/binary_codec.hpp"

namespace crater {
namespace {

constexpr char kMagic[8] = {'C', 'R', 'S', 'T', 'A', 'T', 'E', '1'};
constexpr std::uint32_t kVersion = 1;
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
  std::string file(kMagic, sizeof kMagic);
  BinaryWriter head;
  head.put(kVersion);
  head.put(fnv1a(w.bytes()));
  head.put<std::uint64_t>(w.bytes().size());
  file += head.bytes();
  file += w.bytes();
  writeFileAtomically(path, file);
}

Snapshot readState(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot open stored state");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string data = buffer.str();
  const std::size_t head = sizeof kMagic + 4 + 8 + 8;
  if (data.size() < head || data.compare(0, sizeof kMagic, kMagic, sizeof kMagic) != 0) {
    throw InputError(path.string() + ": not a Crater stored state (bad header)");
  }
  BinaryReader h(std::string_view(data).substr(sizeof kMagic, head - sizeof kMagic));
  const auto version = h.get<std::uint32_t>();
  const auto checksum = h.get<std::uint64_t>();
  const auto size = h.get<std::uint64_t>();
  if (version != kVersion) {
    throw InputError(path.string() + ": stored state version " + std::to_string(version) +
                     ", this Crater reads version " + std::to_string(kVersion));
  }
  const std::string_view payload = std::string_view(data).substr(head);
  if (payload.size() != size) throw InputError(path.string() + ": stored state is truncated");
  if (fnv1a(payload) != checksum) throw InputError(path.string() + ": stored state is corrupt (checksum)");
  Snapshot s;
  try {
    BinaryReader r(payload);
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
