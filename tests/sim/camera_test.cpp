// The camera (sim/renderer, the simulated camera device): objects appear where the pinhole model
// puts them in their colours, the arm occludes what is behind it, frames are deterministic for
// a seed, faults drop or spoil frames, and a frame writes as PNG.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "engine/core/engine.hpp"
#include "hal/camera_geometry.hpp"
#include "scripted.hpp"
#include "sim/trisk.hpp"

namespace osm {
namespace {

using test::Scripted;

struct View {
  hal::RobotModel model = hal::RobotModel::load(test::model_path());
  std::unique_ptr<sim::SimulatedTrisk> trisk;
  Engine engine;

  void make(std::uint32_t seed = 1) {
    sim::TriskConfig c;
    c.scene.seed = seed;
    trisk = std::make_unique<sim::SimulatedTrisk>(model, c);
    engine.attach(trisk.get());
    trisk->scene().add_object({.id = "red",
                               .shape = sim::Shape::Box,
                               .size = {0.05, 0.05, 0.05},
                               .color = "red",
                               .mass = 0.1,
                               .at = {0.45, 0.10}});
    trisk->scene().add_object({.id = "green",
                               .shape = sim::Shape::Sphere,
                               .size = {0.03, 0, 0},
                               .color = "green",
                               .mass = 0.1,
                               .at = {0.60, 0.22}});
    engine.tick();
    trisk->neck().move_joints({hal::kLookAtTable[0], hal::kLookAtTable[1]}, milliseconds(800));
    trisk->arm().move_to(Scripted::down_at(0.30, -0.30, 0.30), milliseconds(800));  // out of view
    for (int i = 0; i < 120; ++i) engine.tick();
  }

  // The pixel where the camera model (pinhole and radial distortion) puts a world point, seen
  // from the true camera pose (ground truth, for the test only).
  cv::Point pixel(const Eigen::Vector3d& p) const {
    const Eigen::Vector2d px =
        *hal::project(trisk->camera().intrinsics(), trisk->scene().link_pose("camera"), p);
    return {static_cast<int>(std::lround(px.x())), static_cast<int>(std::lround(px.y()))};
  }
  Eigen::Vector3i rgb(const hal::Frame& f, cv::Point p) const {
    const std::size_t i = static_cast<std::size_t>((p.y * f.width + p.x) * 3);
    return {f.rgb[i], f.rgb[i + 1], f.rgb[i + 2]};
  }
};

struct Camera : View, ::testing::Test {};

TEST_F(Camera, ObjectsAppearInTheirColoursWhereThePinholeModelPutsThem) {
  make();
  const hal::Frame* f = trisk->camera().frame(-1);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->width, 640);  // the robot's camera (sim::RenderConfig)
  EXPECT_EQ(f->height, 480);
  const Eigen::Vector3i red = rgb(*f, pixel(trisk->scene().object("red")->pose.translation()));
  const Eigen::Vector3i green = rgb(*f, pixel(trisk->scene().object("green")->pose.translation()));
  const Eigen::Vector3i table = rgb(*f, pixel({0.35, 0.28, 0.0}));
  EXPECT_GT(red.x(), red.y() + 80) << red.transpose();
  EXPECT_GT(green.y(), green.x() + 60) << green.transpose();
  EXPECT_GT(table.x(), table.z() + 30) << "the table is brown: " << table.transpose();
}

TEST_F(Camera, TheArmOccludesWhatIsBehindIt) {
  make();
  const cv::Point at = pixel(trisk->scene().object("red")->pose.translation());
  trisk->arm().move_to(Scripted::down_at(0.45, 0.10, 0.14), milliseconds(1000));
  for (int i = 0; i < 150; ++i) engine.tick();
  const Eigen::Vector3i seen = rgb(*trisk->camera().frame(-1), at);
  EXPECT_LT(std::abs(seen.x() - seen.y()), 40)
      << "grey robot, not the red block: " << seen.transpose();
}

TEST_F(Camera, FramesAreDeterministicForASeedAndNoisyAcrossSeeds) {
  make(5);
  const hal::Frame a = *trisk->camera().frame(-1);
  View other;
  other.make(5);
  EXPECT_EQ(a.rgb, other.trisk->camera().frame(-1)->rgb);
  View third;
  third.make(6);
  EXPECT_NE(a.rgb, third.trisk->camera().frame(-1)->rgb);
}

TEST_F(Camera, DropoutStopsFramesAndANoiseBurstSpoilsThem) {
  make();
  const double now = static_cast<double>(engine.sim_time()) / 1e6;
  trisk->inject({sim::FaultKind::CameraDropout, now, now + 0.5, {}});
  const Tick last = trisk->camera().frame(-1)->taken;
  for (int i = 0; i < 40; ++i) engine.tick();
  EXPECT_FALSE(trisk->camera().frame(last)) << "no new frame during the dropout";
  for (int i = 0; i < 20; ++i) engine.tick();
  ASSERT_TRUE(trisk->camera().frame(last)) << "frames again after it";

  auto spread = [&](const hal::Frame& f) {  // mean absolute step between neighbouring pixels
    double sum = 0;
    for (std::size_t i = 3; i < f.rgb.size(); ++i)
      sum += std::abs(int(f.rgb[i]) - int(f.rgb[i - 3]));
    return sum / static_cast<double>(f.rgb.size());
  };
  const double calm = spread(*trisk->camera().frame(-1));
  const double t = static_cast<double>(engine.sim_time()) / 1e6;
  trisk->inject({sim::FaultKind::NoiseBurst, t, t + 0.3, {}});
  for (int i = 0; i < 11; ++i) engine.tick();
  EXPECT_GT(spread(*trisk->camera().frame(-1)), 5 * calm);
}

TEST_F(Camera, AFrameWritesAsPng) {
  make();
  const std::string path = ::testing::TempDir() + "osm_camera.png";
  ASSERT_TRUE(sim::write_png(*trisk->camera().frame(-1), path));
  const cv::Mat back = cv::imread(path);
  EXPECT_EQ(back.cols, 640);
  EXPECT_EQ(back.rows, 480);
}

}  // namespace
}  // namespace osm
