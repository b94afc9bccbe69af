// behaviors/vision/shape_context: shape categories from rendered regions — block, ball,
// cylinder and apple recognised over varied positions, turns, sizes and colours that the
// training scenes did not have, from the silhouette and what its lit top shows (top_face.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

#include "behaviors/vision/segmenter.hpp"
#include "behaviors/vision/shape_context.hpp"
#include "behaviors/vision/top_face.hpp"
#include "hal/camera_geometry.hpp"
#include "sim/renderer.hpp"
#include "sim/scene.hpp"

namespace osm::vision {
namespace {

const std::string kSource = OSM_SOURCE_DIR;

TEST(ShapeContext, IsTheSameForAShapeMovedAndTurned) {
  std::vector<std::pair<int, int>> square, moved;
  for (int i = 0; i < 40; ++i) {
    const std::pair<int, int> edge[] = {{i, 0}, {40, i}, {40 - i, 40}, {0, 40 - i}};
    for (const auto& [x, y] : edge) {
      square.emplace_back(x, y);
      moved.emplace_back(100 + y, 50 - x);  // turned a quarter and moved
    }
  }
  std::vector<std::pair<int, int>> line;
  for (int i = 0; i < 160; ++i) line.emplace_back(i, i / 20);
  const ShapeContext a = shape_context(square), b = shape_context(moved), c = shape_context(line);
  EXPECT_LT(shape_distance(a, b), 0.05);
  EXPECT_GT(shape_distance(a, c), 3 * shape_distance(a, b) + 0.05);
}

TEST(ShapeModel, TrainingFileErrorsNameTheLine) {
  const std::string path = ::testing::TempDir() + "osm_bad_shapes.train";
  std::FILE* f = std::fopen(path.c_str(), "w");
  std::fputs("# shapes\nball 1 2 3\n", f);
  std::fclose(f);
  EXPECT_THROW(
      {
        try {
          ShapeModel::load(path);
        } catch (const ShapeModelError& e) {
          EXPECT_EQ(std::string(e.what()),
                    path + ":2: expected LABEL and at least 8 pairs of whole-number x y");
          throw;
        }
      },
      ShapeModelError);
}

TEST(ShapeModel, RecognisesBlockBallCylinderAndAppleOverVariedPoses) {
  const hal::RobotModel model = hal::RobotModel::load(kSource + "/sim/models/trisk.urdf");
  const ColorModel colors = ColorModel::load(kSource + "/behaviors/vision/colors.train");
  const ShapeModel shapes = ShapeModel::load(kSource + "/behaviors/vision/shapes.train");
  std::mt19937_64 rng(2024);  // not the training scenes' seed
  std::uniform_real_distribution<double> yaw(-1.5, 1.5), size(0.035, 0.055);
  const std::map<sim::Shape, std::string> names = {{sim::Shape::Box, "block"},
                                                   {sim::Shape::Sphere, "ball"},
                                                   {sim::Shape::Cylinder, "cylinder"},
                                                   {sim::Shape::Apple, "apple"}};
  const char* palette[] = {"red", "green", "blue", "yellow", "white", "black", "gray"};
  std::map<std::string, std::pair<int, int>> score;  // right, seen
  for (int layout = 0; layout < 4; ++layout) {
    sim::Scene scene(model, {.seed = static_cast<std::uint32_t>(layout + 40)});
    scene.actuator("neck_tilt").target = 0.95;
    scene.actuator("shoulder_yaw").target = -1.57;
    for (int i = 0; i < 1000; ++i) scene.step();
    int n = 0;
    for (double x : {0.35, 0.5, 0.65}) {
      for (double y : {-0.25, -0.08, 0.08, 0.25}) {
        const auto shape = static_cast<sim::Shape>((n + layout) % 4);
        const double s = size(rng);
        scene.add_object({.id = "o" + std::to_string(n),
                          .shape = shape,
                          .size = shape == sim::Shape::Box ? Eigen::Vector3d(s, s, s)
                                  : shape == sim::Shape::Cylinder
                                      ? Eigen::Vector3d(s / 2, 0, s * 1.5)
                                      : Eigen::Vector3d(s / 2 + 0.01, 0, 0),
                          .color = palette[(n * 3 + layout) % 7],
                          .at = {x + 0.02 * layout, y},
                          .yaw = yaw(rng)});
        ++n;
      }
    }
    for (int i = 0; i < 300; ++i) scene.step();
    const sim::Renderer renderer;
    std::mt19937_64 noise(static_cast<std::uint64_t>(layout) + 99);
    const hal::Frame f = renderer.render(scene, scene.link_pose("camera"), 0, noise);
    Segmenter segmenter(colors);
    const std::vector<Region>& regions = segmenter.segment(f);
    for (const sim::Scene::ObjectState& o : scene.objects()) {
      const Eigen::Vector2d px =
          *hal::project(renderer.intrinsics(), scene.link_pose("camera"), o.pose.translation());
      for (const Region& r : regions) {
        if (!segmenter.contains(r, static_cast<int>(std::lround(px.x())),
                                static_cast<int>(std::lround(px.y())))) {
          continue;
        }
        // What the top shows, as the shape categoriser is told it: measured on the plane of the
        // top as the coordinate transform measures it.
        const std::string& truth = names.at(o.spec.shape);
        TopShape top = TopShape::Unknown;
        if (const auto face = top_face(segmenter, r)) {
          const Eigen::Isometry3d camera = scene.link_pose("camera");
          const auto measured = top_height(segmenter, r, renderer.intrinsics(), camera, 0.0);
          const double height = measured ? measured->height : 0.0;
          const auto outline = top_outline(segmenter, r, renderer.intrinsics(), camera, height);
          top = top_shape(face->side_share, outline ? outline->squareness : 0.0, 0.05, 0.87);
        }
        const ShapeGuess guess = shapes.recognize(segmenter.boundary(r), top);
        score[truth].first += guess.label == truth;
        score[truth].second += 1;
      }
    }
  }
  for (const auto& [label, s] : score) {
    EXPECT_GE(s.second, 10) << label;
    EXPECT_GE(s.first, s.second * 9 / 10) << label << ": " << s.first << " of " << s.second;
    RecordProperty(label + "_right", std::to_string(s.first) + "/" + std::to_string(s.second));
  }
  EXPECT_EQ(score.size(), 4u);
}

}  // namespace
}  // namespace osm::vision
