// Picking a disk on a stored state, against positions and contacts chosen by hand; and the
// trajectory table the plots draw from.
#include <gtest/gtest.h>

#include <cmath>

#include "view/disk_pick.hpp"
#include "view/run_reader.hpp"

namespace crater {
namespace {

int add(Snapshot& s, double x, double y, double r, BodyKind kind = BodyKind::kGrain) {
  s.id.push_back(static_cast<std::uint32_t>(100 + s.x.size()));
  s.kind.push_back(kind);
  s.x.push_back(x);
  s.y.push_back(y);
  s.vx.push_back(static_cast<float>(s.x.size()));
  s.vy.push_back(-1.0f);
  s.omega.push_back(2.5f);
  s.angle.push_back(0.0f);
  s.radius.push_back(static_cast<float>(r));
  s.contact_force.push_back(0.0f);
  return static_cast<int>(s.x.size()) - 1;
}

// Two 1 mm disks touching at x = 1 mm, a 2 mm disk above them, one wall contact.
Snapshot three() {
  Snapshot s;
  const int a = add(s, 0.0, 0.0, 1e-3);
  const int b = add(s, 2e-3, 0.0, 1e-3);
  const int c = add(s, 1e-3, 2.5e-3, 2e-3, BodyKind::kProjectile);
  s.contacts = {{a, b, 0.5f, 0.0f}, {a, -3, 0.25f, 0.0f}, {b, c, 0.75f, 0.1f}};
  s.contact_force = {0.75f, 1.25f, 0.75f};
  (void)c;
  return s;
}

TEST(ViewDiskPick, ThePointsDiskWithItsContactsAndForce) {
  const Snapshot s = three();
  const auto a = pickDisk(s, -0.5e-3, 0.3e-3);  // inside the first disk only
  ASSERT_TRUE(a.has_value());
  EXPECT_EQ(a->id, 100u);
  EXPECT_EQ(a->kind, "grain");
  EXPECT_EQ(a->contacts, 2);  // the other disk and the floor
  EXPECT_FLOAT_EQ(static_cast<float>(a->force), 0.75f);
  EXPECT_FLOAT_EQ(static_cast<float>(a->max_contact_force), 0.5f);
  EXPECT_DOUBLE_EQ(a->vx, 1.0);
  EXPECT_DOUBLE_EQ(a->omega, 2.5);

  const auto c = pickDisk(s, 1e-3, 4.0e-3);
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->id, 102u);
  EXPECT_EQ(c->kind, "projectile");
  EXPECT_EQ(c->contacts, 1);
  EXPECT_NEAR(c->radius, 2e-3, 1e-9);
}

TEST(ViewDiskPick, OverlapGoesToTheNearestCentreAndEmptySpaceToNone) {
  const Snapshot s = three();
  // (1.9, 0.5) mm: b's centre 0.51 mm away (inside its 1 mm), c's 2.19 mm (outside 2 mm).
  EXPECT_EQ(pickDisk(s, 1.9e-3, 0.5e-3)->id, 101u);
  // (1.6, 0.8) mm: inside b (0.89 mm) and c (1.80 mm), outside a (1.79 mm): b is nearer.
  EXPECT_EQ(pickDisk(s, 1.6e-3, 0.8e-3)->id, 101u);
  // (1.0 mm, 1.2 mm): a and b at 1.56 mm (outside), c at 1.3 mm (inside): c.
  EXPECT_EQ(pickDisk(s, 1.0e-3, 1.2e-3)->id, 102u);
  EXPECT_FALSE(pickDisk(s, 5e-3, -3e-3).has_value());
  EXPECT_FALSE(pickDisk(Snapshot{}, 0.0, 0.0).has_value());
}

TEST(ViewDiskPick, ById) {
  const Snapshot s = three();
  EXPECT_EQ(findDisk(s, 101)->index, 1u);
  EXPECT_FALSE(findDisk(s, 7).has_value());
}

TEST(ViewTrajectory, ReadsRowsAndSkipsACutRow) {
  const TrajectoryTable t = parseTrajectoryCsv(
      "t,x,y,vx,vy,omega,fx,fy,torque\n"
      "0,0.02,0.05,0,-10,0,0,0,0\n"
      "1e-4,0.02,0.049,0.1,-9.5,3,1,2,0\n"
      "2e-4,0.02,0.04");  // a run in progress stopped writing mid-row
  ASSERT_EQ(t.t.size(), 2u);
  EXPECT_DOUBLE_EQ(t.t[1], 1e-4);
  EXPECT_DOUBLE_EQ(t.y[1], 0.049);
  EXPECT_DOUBLE_EQ(t.vy[1], -9.5);
  EXPECT_DOUBLE_EQ(t.omega[1], 3.0);
  EXPECT_TRUE(parseTrajectoryCsv("").t.empty());
}

}  // namespace
}  // namespace crater
