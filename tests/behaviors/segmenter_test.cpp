// behaviors/vision: the colour model and the segmenter on rendered scenes — every object's
// region is found in its own colour, its centroid within 2 px of where the camera model puts the
// object's centre, and the table, floor and robot make no regions.
#include <gtest/gtest.h>

#include <cmath>

#include "behaviors/vision/segmenter.hpp"
#include "behaviors/vision/vision.hpp"
#include "hal/camera_geometry.hpp"
#include "sim/palette.hpp"
#include "sim/renderer.hpp"
#include "sim/scene.hpp"

namespace osm::vision {
namespace {

const std::string kSource = OSM_SOURCE_DIR;

const ColorModel& colors() {
  static const ColorModel m = ColorModel::load(kSource + "/behaviors/vision/colors.train");
  return m;
}

struct Seen {
  hal::Frame frame;
  hal::Intrinsics k;
  Eigen::Isometry3d camera;
};

Seen look(sim::Scene& scene, std::uint64_t seed) {
  scene.actuator("neck_tilt").target = 0.95;
  scene.actuator("shoulder_yaw").target = -1.4;  // the arm out of the way
  for (int i = 0; i < 1000; ++i) scene.step();
  const sim::Renderer renderer;
  std::mt19937_64 rng(seed);
  const Eigen::Isometry3d camera = scene.link_pose("camera");
  return {renderer.render(scene, camera, 0, rng), renderer.intrinsics(), camera};
}

TEST(ColorModel, TrainingFileErrorsNameTheLine) {
  const std::string path = ::testing::TempDir() + "osm_bad.train";
  std::FILE* f = std::fopen(path.c_str(), "w");
  std::fputs("background table\nred 200 30 30\nred 200 30\n", f);
  std::fclose(f);
  try {
    ColorModel::load(path);
    FAIL() << "accepted";
  } catch (const ColorModelError& e) {
    EXPECT_EQ(std::string(e.what()), path + ":3: expected LABEL R G B with values 0..255");
  }
}

TEST(ColorModel, ClassifiesTheTrainedColoursAndKnowsTheBackground) {
  const ColorModel& m = colors();
  for (const char* c : {"red", "green", "blue", "yellow", "white", "black", "gray"}) {
    const Eigen::Vector3d rgb = sim::color_rgb(c);
    const std::uint8_t got =
        m.classify(static_cast<int>(rgb.x()), static_cast<int>(rgb.y()), static_cast<int>(rgb.z()));
    EXPECT_EQ(m.name(got), c);
    EXPECT_TRUE(m.is_object(got));
  }
  EXPECT_FALSE(m.is_object(m.category("table")));
  EXPECT_FALSE(m.is_object(m.category("robot")));
  EXPECT_EQ(m.classify(255, 0, 255), ColorModel::kNone) << "magenta was never taught";
}

// The RGB table is the YUV table resampled: they agree on (nearly) every trained example.
TEST(ColorModel, TheRgbTableAgreesWithTheYuvTable) {
  const ColorTraining t = read_training(kSource + "/behaviors/vision/colors.train");
  std::size_t agree = 0;
  for (const ColorExample& e : t.examples) {
    int y, u, v;
    to_yuv(e.r, e.g, e.b, y, u, v);
    agree += colors().classify(e.r, e.g, e.b) == colors().classify_yuv(y, u, v);
  }
  EXPECT_GT(static_cast<double>(agree), 0.98 * static_cast<double>(t.examples.size()));
}

TEST(Segmenter, FindsEveryObjectInItsColourWhereTheCameraSeesIt) {
  const hal::RobotModel model = hal::RobotModel::load(kSource + "/sim/models/trisk.urdf");
  const std::vector<std::string> names = {"red",   "green", "blue", "yellow",
                                          "white", "black", "gray"};
  int checked = 0;
  for (int layout = 0; layout < 3; ++layout) {
    sim::Scene scene(model, {.seed = static_cast<std::uint32_t>(layout + 1)});
    for (std::size_t i = 0; i < names.size(); ++i) {
      const double x = 0.33 + 0.12 * static_cast<double>((i + layout) % 4);
      const double y = -0.27 + 0.18 * static_cast<double>(i / 2 + layout % 2) - 0.05 * layout;
      const bool ball = (i + layout) % 2 == 1;
      scene.add_object(
          {.id = names[i],
           .shape = ball ? sim::Shape::Sphere : sim::Shape::Box,
           .size = ball ? Eigen::Vector3d(0.03, 0, 0) : Eigen::Vector3d(0.05, 0.05, 0.05),
           .color = names[i],
           .at = {x, y},
           .yaw = 0.3 * layout});
    }
    const Seen seen = look(scene, 10 + static_cast<std::uint64_t>(layout));
    Segmenter segmenter(colors());
    const std::vector<Region>& regions = segmenter.segment(seen.frame);
    EXPECT_EQ(regions.size(), names.size()) << "layout " << layout;
    for (const std::string& name : names) {
      const Eigen::Vector2d truth =
          *hal::project(seen.k, seen.camera, scene.object(name)->pose.translation());
      const Region* best = nullptr;
      for (const Region& r : regions) {
        if (!best || std::hypot(r.cx - truth.x(), r.cy - truth.y()) <
                         std::hypot(best->cx - truth.x(), best->cy - truth.y())) {
          best = &r;
        }
      }
      ASSERT_NE(best, nullptr);
      EXPECT_EQ(colors().name(best->color), name) << "layout " << layout;
      EXPECT_LT(std::hypot(best->cx - truth.x(), best->cy - truth.y()), 2.0)
          << name << " in layout " << layout << ": region at (" << best->cx << ", " << best->cy
          << "), object at (" << truth.x() << ", " << truth.y() << ")";
      ++checked;
    }
  }
  EXPECT_EQ(checked, 21);
}

TEST(Segmenter, RegionPixelsAndBoundary) {
  hal::Frame f{20, 10, {}, 0};
  for (int i = 0; i < 200; ++i) f.rgb.insert(f.rgb.end(), {150, 115, 80});  // the table
  const Eigen::Vector3d red = sim::color_rgb("red");
  for (int y = 2; y <= 7; ++y) {
    for (int x = 3; x <= 12; ++x) {
      std::uint8_t* p = &f.rgb[static_cast<std::size_t>((y * 20 + x) * 3)];
      p[0] = static_cast<std::uint8_t>(red.x());
      p[1] = static_cast<std::uint8_t>(red.y());
      p[2] = static_cast<std::uint8_t>(red.z());
    }
  }
  Segmenter s(colors(), 10);
  const auto& regions = s.segment(f);
  ASSERT_EQ(regions.size(), 1u);
  const Region& r = regions[0];
  EXPECT_EQ(r.area, 60);
  EXPECT_DOUBLE_EQ(r.cx, 7.5);
  EXPECT_DOUBLE_EQ(r.cy, 4.5);
  EXPECT_EQ(r.x0, 3);
  EXPECT_EQ(r.y1, 7);
  EXPECT_TRUE(s.contains(r, 3, 2));
  EXPECT_FALSE(s.contains(r, 2, 2));
  EXPECT_EQ(s.boundary(r).size(), 2u * 10 + 2u * 4);
}

// A frame of table with the pixels `inside` picks painted `color`.
template <typename Inside>
hal::Frame painted(int w, int h, const char* color, Inside inside) {
  hal::Frame f{w, h, {}, 0};
  const Eigen::Vector3d c = sim::color_rgb(color);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (inside(x, y)) {
        f.rgb.insert(f.rgb.end(),
                     {static_cast<std::uint8_t>(c.x()), static_cast<std::uint8_t>(c.y()),
                      static_cast<std::uint8_t>(c.z())});
      } else {
        f.rgb.insert(f.rgb.end(), {150, 115, 80});
      }
    }
  }
  return f;
}

// Two white tops that meet in the image — a near cube's top corner reaching into the far disc's
// top — are two regions, split at the waist between them; one top alone, wide in the middle and
// narrow at its ends, stays one.
TEST(Segmenter, TwoTopsOfOneColourMeetingAtAWaistAreTwoRegions) {
  auto disc = [](int x, int y) {
    return std::pow((x - 30) / 14.0, 2) + std::pow((y - 12) / 8.0, 2) <= 1;
  };
  auto diamond = [](int x, int y) {
    return std::abs(x - 32) / 16.0 + std::abs(y - 30) / 11.0 <= 1;
  };
  Segmenter s(colors(), 20);
  const auto& two = s.segment(
      painted(64, 48, "white", [&](int x, int y) { return disc(x, y) || diamond(x, y); }));
  ASSERT_EQ(two.size(), 2u) << "joined at the waist";
  EXPECT_NEAR(two[0].cy, 12, 1.5);  // the far disc first (raster order), then the cube's top
  EXPECT_NEAR(two[1].cy, 30, 1.5);
  int both = 0;  // every painted pixel is in one of them
  for (int y = 0; y < 48; ++y) {
    for (int x = 0; x < 64; ++x) both += disc(x, y) || diamond(x, y);
  }
  EXPECT_EQ(two[0].area + two[1].area, both);
  EXPECT_EQ(s.segment(painted(64, 48, "white", disc)).size(), 1u);
  EXPECT_EQ(s.segment(painted(64, 48, "white", diamond)).size(), 1u);
}

// The occlusion zone covers a point inside one of its polygons or within the margin of one,
// and — given a region's half extent as reach — a region the zone overlaps only in part.
TEST(OcclusionZone, CoversPointsInsideNearAndRegionsItOverlaps) {
  const OcclusionZone zone{{{{100, 100}, {140, 100}, {140, 200}, {100, 200}}}, 8};
  EXPECT_TRUE(zone.contains({120, 150}));
  EXPECT_TRUE(zone.contains({146, 150}));     // within the margin
  EXPECT_FALSE(zone.contains({155, 150}));    // beyond it
  EXPECT_TRUE(zone.contains({155, 150}, 8));  // a region 16 px wide reaches under the zone
  EXPECT_FALSE(zone.contains({175, 150}, 8));
}

}  // namespace
}  // namespace osm::vision
