// hal/camera_geometry: the camera model and its inverse agree — distortion is undone, a table
// point projected and cast back lands where it was, and far points never fold into view.
#include <gtest/gtest.h>

#include "hal/camera_geometry.hpp"

namespace osm::hal {
namespace {

Intrinsics camera_k() { return {277, 277, 160, 120, 320, 240, -0.06, 0.01}; }

Eigen::Isometry3d looking_down() {
  Eigen::Isometry3d c = Eigen::Isometry3d::Identity();
  c.translation() = Eigen::Vector3d(-0.04, 0, 0.79);
  c.linear() = Eigen::AngleAxisd(0.95, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return c;
}

TEST(CameraGeometry, UndistortInvertsDistort) {
  const Intrinsics k = camera_k();
  for (double x = -0.6; x <= 0.6; x += 0.1) {
    for (double y = -0.45; y <= 0.45; y += 0.15) {
      const Eigen::Vector2d n(x, y);
      EXPECT_NEAR((undistort(k, distort(k, n)) - n).norm(), 0.0, 1e-9) << x << ", " << y;
    }
  }
  EXPECT_LT(distort(k, {0.5, 0}).x(), 0.5) << "barrel distortion pulls points in";
}

TEST(CameraGeometry, TablePointsRoundTripThroughTheImage) {
  const Intrinsics k = camera_k();
  const Eigen::Isometry3d cam = looking_down();
  int seen = 0;
  for (double x = 0.25; x <= 0.8; x += 0.05) {
    for (double y = -0.4; y <= 0.4; y += 0.05) {
      const Eigen::Vector3d p(x, y, 0.02);
      const auto px = project(k, cam, p);
      ASSERT_TRUE(px);
      if (px->x() < 0 || px->x() >= k.width || px->y() < 0 || px->y() >= k.height) continue;
      ++seen;
      const auto back = on_plane(k, cam, *px, 0.02);
      ASSERT_TRUE(back);
      EXPECT_NEAR((*back - p).norm(), 0.0, 1e-6);
    }
  }
  EXPECT_GT(seen, 50);
}

TEST(CameraGeometry, PointsBehindOrFarOffAxisStayOutOfView) {
  const Intrinsics k = camera_k();
  const Eigen::Isometry3d cam = looking_down();
  EXPECT_FALSE(project(k, cam, Eigen::Vector3d(-1, 0, 0.79)));         // behind
  const auto side = project(k, cam, Eigen::Vector3d(0.0, 0.6, 0.35));  // far to the left
  ASSERT_TRUE(side);
  EXPECT_LT(side->x(), 0);
}

}  // namespace
}  // namespace osm::hal
