// behaviors/vision/mean_shift: a template from the segmenter's region is followed across the
// table — the object carried a centimetre a frame past other objects — within 1 % of the image's
// width (3 px at 320 pixels across, where the tracker follows it) of where the camera model puts
// it, with good confidence; and a vanished object is not claimed with confidence.
#include <gtest/gtest.h>

#include <cmath>

#include "behaviors/vision/mean_shift.hpp"
#include "hal/camera_geometry.hpp"
#include "sim/renderer.hpp"
#include "sim/scene.hpp"

namespace osm::vision {
namespace {

const std::string kSource = OSM_SOURCE_DIR;

struct MeanShift : ::testing::Test {
  hal::RobotModel model = hal::RobotModel::load(kSource + "/sim/models/trisk.urdf");
  ColorModel colors = ColorModel::load(kSource + "/behaviors/vision/colors.train");
  sim::Scene scene{model};
  sim::Renderer renderer;
  std::mt19937_64 rng{5};
  Segmenter segmenter{colors};
  MeanShiftTracker tracker;

  void SetUp() override {
    scene.actuator("neck_tilt").target = 0.95;
    scene.actuator("shoulder_yaw").target = -1.57;
    for (int i = 0; i < 1000; ++i) scene.step();
    scene.add_object({.id = "cup",
                      .shape = sim::Shape::Cylinder,
                      .size = {0.03, 0, 0.08},
                      .color = "blue",
                      .at = {0.40, -0.20}});
    scene.add_object({.id = "ball",
                      .shape = sim::Shape::Sphere,
                      .size = {0.03, 0, 0},
                      .color = "red",
                      .at = {0.55, 0.0}});
    scene.add_object({.id = "block", .color = "green", .at = {0.40, 0.15}});
    for (int i = 0; i < 200; ++i) scene.step();
  }
  hal::Frame frame(Tick t) { return renderer.render(scene, scene.link_pose("camera"), t, rng); }
  Eigen::Vector2d seen(const std::string& id) {
    return *hal::project(renderer.intrinsics(), scene.link_pose("camera"),
                         scene.object(id)->pose.translation());
  }
  // The template of `id` from its region in a fresh frame; its region's centroid.
  Eigen::Vector2d take(const std::string& id) {
    const hal::Frame f = frame(0);
    const Eigen::Vector2d at = seen(id);
    for (const Region& r : segmenter.segment(f)) {
      if (segmenter.contains(r, int(at.x()), int(at.y()))) {
        tracker.set_template(f, r);
        return {r.cx, r.cy};
      }
    }
    ADD_FAILURE() << "no region for " << id;
    return at;
  }
};

TEST_F(MeanShift, StaysOnAStillObject) {
  const Eigen::Vector2d start = take("cup");
  for (int i = 1; i <= 5; ++i) {
    const MeanShiftResult r = tracker.track(frame(i));
    ASSERT_TRUE(r.ok) << r.confidence;
    EXPECT_LT(std::hypot(r.x - start.x(), r.y - start.y()), 1.5);
  }
}

TEST_F(MeanShift, FollowsACarriedObjectPastOthers) {
  const Eigen::Vector2d offset = take("cup") - seen("cup");  // centroid against centre
  double worst = 0;
  for (int i = 1; i <= 30; ++i) {  // 30 cm towards the robot's left, past the ball's row
    const Eigen::Vector3d at = scene.object("cup")->pose.translation();
    scene.set_object_pose("cup", {at.x() + 0.003, at.y() + 0.01, at.z()}, 0);
    for (int k = 0; k < 5; ++k) scene.step();
    const MeanShiftResult r = tracker.track(frame(i));
    const Eigen::Vector2d truth = seen("cup") + offset;
    ASSERT_TRUE(r.ok) << "frame " << i << " confidence " << r.confidence;
    worst = std::max(worst, std::hypot(r.x - truth.x(), r.y - truth.y()));
  }
  EXPECT_LT(worst, 0.01 * renderer.intrinsics().width);
  RecordProperty("worst_px", std::to_string(worst));
}

TEST_F(MeanShift, AVanishedObjectIsNotClaimedWithConfidence) {
  take("block");
  EXPECT_TRUE(tracker.track(frame(1)).ok);
  scene.remove_object("block");
  const MeanShiftResult gone = tracker.track(frame(2));
  EXPECT_FALSE(gone.ok) << gone.confidence;
  EXPECT_LT(gone.confidence, 0.01);
}

}  // namespace
}  // namespace osm::vision
