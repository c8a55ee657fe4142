// Lees-Edwards box: minimum image and image velocities by hand.
#include <gtest/gtest.h>

#include "state/Box.hpp"

using namespace demShear;

TEST(LeesEdwardsBox, MinimumImageAcrossTheShearedBoundary) {
  LeesEdwardsBox b;
  b.L = Vec3(10, 8, 6);
  b.gammaDot = 0.1;
  b.strain = 0.3;  // offset = 0.3 * 8 = 2.4
  EXPECT_NEAR(b.offset(), 2.4, 1e-14);
  // i near the top, j near the bottom: j's nearest image is above the box,
  // displaced by +offset in x and moving at +gammaDot Ly
  Vec3 rij;
  double dvx;
  b.minimumImage(Vec3(5.0, 7.5, 3.0), Vec3(3.0, 0.5, 3.0), rij, dvx);
  EXPECT_NEAR(rij.y(), 7.5 - (0.5 + 8.0), 1e-14);
  EXPECT_NEAR(rij.x(), 5.0 - (3.0 + 2.4), 1e-14);
  EXPECT_NEAR(dvx, 0.1 * 8.0, 1e-15);
  // and the other way round
  b.minimumImage(Vec3(3.0, 0.5, 3.0), Vec3(5.0, 7.5, 3.0), rij, dvx);
  EXPECT_NEAR(rij.y(), 0.5 - (7.5 - 8.0), 1e-14);
  EXPECT_NEAR(rij.x(), 3.0 - (5.0 - 2.4), 1e-14);
  EXPECT_NEAR(dvx, -0.8, 1e-15);
}

TEST(LeesEdwardsBox, OffsetWrapsLikeTheFlippedTiltedBox) {
  // strain +0.5 and -0.5 give the same lattice of images when Lx = Ly
  LeesEdwardsBox a, b;
  a.L = b.L = Vec3(8, 8, 8);
  a.strain = 0.5;
  b.strain = -0.5;
  EXPECT_NEAR(a.offset(), b.offset(), 1e-14);
  Vec3 r1, r2;
  double v1, v2;
  a.minimumImage(Vec3(1, 7.9, 1), Vec3(6, 0.2, 1), r1, v1);
  b.minimumImage(Vec3(1, 7.9, 1), Vec3(6, 0.2, 1), r2, v2);
  EXPECT_NEAR((r1 - r2).norm(), 0.0, 1e-13);
  // a full strain of Lx/Ly is the identity
  a.strain = 1.0;
  EXPECT_NEAR(a.offset(), 0.0, 1e-14);
}

TEST(LeesEdwardsBox, WrapShiftsPositionAndVelocity) {
  LeesEdwardsBox b;
  b.L = Vec3(10, 8, 6);
  b.gammaDot = 0.1;
  b.strain = 0.3;
  Vec3 r(4.0, 8.2, 6.5);
  double vx = 0.45;
  b.wrap(r, vx);
  EXPECT_NEAR(r.y(), 0.2, 1e-14);
  EXPECT_NEAR(r.x(), 4.0 - 2.4, 1e-14);
  EXPECT_NEAR(r.z(), 0.5, 1e-14);
  EXPECT_NEAR(vx, 0.45 - 0.8, 1e-15);
  // the peculiar velocity v - gammaDot (y - Ly/2) is unchanged by the wrap
  EXPECT_NEAR(vx - b.streaming(r.y()), 0.45 - b.streaming(8.2), 1e-14);
}
