// Binary files (stored states, bed cache) are complete or refused: a truncated, corrupt,
// foreign or wrong-version file gives InputError naming the file.
#include <gtest/gtest.h>

#include <fstream>

#include "core/errors.hpp"
#include "io/framed_file.hpp"
#include "io/state_store.hpp"
#include "support/test_support.hpp"

namespace crater {
namespace {

const FileFormat kFormat{"TESTFMT1", 7, "test file", " (advice)"};

std::string errorOf(const std::filesystem::path& path, const FileFormat& format = kFormat) {
  try {
    readFramedFile(path, format);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(FramedFile, RoundTripsAndRefusesDamage) {
  const auto dir = test::freshDirectory("framed");
  const auto path = dir / "a.bin";
  writeFramedFile(path, kFormat, "payload bytes");
  EXPECT_EQ(readFramedFile(path, kFormat).value(), "payload bytes");
  EXPECT_FALSE(readFramedFile(dir / "missing.bin", kFormat).has_value());

  const std::string whole = test::readFile(path);
  test::writeFile(path, whole.substr(0, whole.size() - 3));
  EXPECT_NE(errorOf(path).find("truncated"), std::string::npos);
  std::string flipped = whole;
  flipped.back() ^= 1;
  test::writeFile(path, flipped);
  EXPECT_NE(errorOf(path).find("corrupt"), std::string::npos);
  test::writeFile(path, "garbage that is long enough to have a header of 28 bytes");
  EXPECT_NE(errorOf(path).find("not a Crater test file"), std::string::npos);
  test::writeFile(path, whole);
  const FileFormat newer{"TESTFMT1", 8, "test file", ""};
  EXPECT_NE(errorOf(path, newer).find("version 7, this Crater reads version 8"), std::string::npos);
  EXPECT_NE(errorOf(dir / "a.bin", newer).find(path.string()), std::string::npos);
}

TEST(StateStore, RoundTripsASnapshotAndRefusesATruncatedOne) {
  Snapshot s;
  s.time = 0.25;
  s.box_width = 0.1;
  s.wall_bottom = true;
  s.id = {0, 1};
  s.kind = {BodyKind::kGrain, BodyKind::kProjectile};
  s.x = {0.01, 0.02};
  s.y = {0.03, 0.04};
  s.vx = s.vy = s.omega = s.angle = {1.0f, 2.0f};
  s.radius = {1e-3f, 4e-3f};
  s.contact_force = {0.5f, 0.5f};
  s.contacts = {{0, 1, 0.5f, 0.1f}};
  const auto dir = test::freshDirectory("state-store");
  const auto path = statePath(dir, 3);
  writeState(path, s);
  const Snapshot r = readState(path);
  EXPECT_EQ(r.time, s.time);
  EXPECT_EQ(r.x, s.x);
  EXPECT_EQ(r.kind, s.kind);
  ASSERT_EQ(r.contacts.size(), 1u);
  EXPECT_EQ(r.contacts[0].j, 1);
  EXPECT_TRUE(r.wall_bottom);
  EXPECT_EQ(listStates(dir).size(), 1u);
  const std::string whole = test::readFile(path);
  test::writeFile(path, whole.substr(0, whole.size() / 2));
  EXPECT_THROW(readState(path), InputError);
}

}  // namespace
}  // namespace crater
