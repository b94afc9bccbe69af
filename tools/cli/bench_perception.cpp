// `osm bench perception`: what seeing costs (thesis §4.5.2, §4.7.2), on a ten-object scene.
//
//  segment_ms_320x240        classifying and segmenting one rendered frame, at each size
//  segment_ms_640x480
//  meanshift_ms              one mean-shift step (an object's template followed in the next frame)
//  shape_ms                  one shape recognition (a block's region against the trained examples)
//  perception_ms_per_sim_s   the vision behaviors' share of the tick (segmentation, trackers,
//                            categorisers, transforms, body schemas) per simulated second at
//                            10 frames a second, from 5 s to 15 s: a run with them less the same
//                            run without
//  perception_ms_per_sim_s_first_5s   the same over the first 5 s, while the schemas are made
//                            and their shapes recognised
//  schemas                   object schemas at the end of that run (10 expected)
#include <cstdio>
#include <memory>
#include <string>

#include "behaviors/trisk.hpp"
#include "behaviors/vision/mean_shift.hpp"
#include "behaviors/vision/segmenter.hpp"
#include "behaviors/vision/shape_context.hpp"
#include "sim/trisk.hpp"
#include "tools/cli/commands.hpp"
#include "tools/cli/data.hpp"
#include "tools/cli/timing.hpp"

namespace osm::cli {
namespace {

constexpr const char* kUsage =
    "usage: osm bench perception [--json]\n"
    "\n"
    "Measures vision on a ten-object scene: segmenting one frame at 320x240 and 640x480, and\n"
    "the vision behaviors' cost per simulated second.\n"
    "  --json   print one JSON object instead of a table\n";

void add_ten_objects(sim::Scene& scene) {
  const char* colors[] = {"red", "green", "blue", "yellow", "white", "black", "gray"};
  for (int i = 0; i < 10; ++i) {
    const auto shape = static_cast<sim::Shape>(i % 4);
    scene.add_object({.id = "o" + std::to_string(i),
                      .shape = shape,
                      .size = shape == sim::Shape::Box        ? Eigen::Vector3d(0.05, 0.05, 0.05)
                              : shape == sim::Shape::Cylinder ? Eigen::Vector3d(0.025, 0, 0.06)
                                                              : Eigen::Vector3d(0.03, 0, 0),
                      .color = colors[i % 7],
                      .at = {0.33 + 0.12 * (i % 4), -0.28 + 0.14 * (i / 4) + 0.03 * (i % 2)}});
  }
}

hal::Frame ten_object_frame(const hal::RobotModel& model, int width, int height) {
  sim::Scene scene(model);
  add_ten_objects(scene);
  scene.actuator("neck_tilt").target = hal::kLookAtTable[1];
  scene.actuator("shoulder_yaw").target = hal::kArmHome[0];
  for (int i = 0; i < 1000; ++i) scene.step();
  const sim::Renderer renderer({.width = width, .height = height});
  std::mt19937_64 rng(1);
  return renderer.render(scene, scene.link_pose("camera"), 0, rng);
}

// The mean wall milliseconds of `f`, best of three rounds of `times`.
template <class F>
double mean_ms(int times, F&& f) {
  return best_of(3,
                 [&] {
                   const auto start = Clock::now();
                   for (int i = 0; i < times; ++i) f();
                   return elapsed_ns(start) / times;
                 }) /
         1e6;
}

double segment_ms(const hal::RobotModel& model, const vision::ColorModel& colors, int width,
                  int height) {
  const hal::Frame frame = ten_object_frame(model, width, height);
  vision::Segmenter segmenter(colors);
  return mean_ms(50, [&] { segmenter.segment(frame); });
}

double meanshift_ms(const hal::RobotModel& model, const vision::ColorModel& colors) {
  vision::Segmenter segmenter(colors);
  const hal::Frame frame = ten_object_frame(model, 320, 240);
  const std::vector<vision::Region>& regions = segmenter.segment(frame);
  if (regions.empty()) return 0;
  vision::MeanShiftTracker tracker;
  tracker.set_template(frame, regions.front());
  return mean_ms(50, [&] { tracker.track(frame); });
}

double shape_ms(const hal::RobotModel& model, const vision::ColorModel& colors) {
  const vision::ShapeModel shapes =
      vision::ShapeModel::load(behaviors_dir() + "/vision/shapes.train");
  vision::Segmenter segmenter(colors);
  const std::vector<vision::Region>& regions = segmenter.segment(ten_object_frame(model, 320, 240));
  if (regions.empty()) return 0;
  const std::vector<std::pair<int, int>> edge = segmenter.boundary(regions.front());
  return mean_ms(20, [&] { shapes.recognize(edge); });
}

struct Run {
  double first_ms = 0, steady_ms = 0;  // wall time of the first kFirstS, and of the next kSteadyS
  std::size_t schemas = 0;
};

constexpr double kFirstS = 5, kSteadyS = 10;

Run run_scene(const hal::RobotModel& model, bool with_vision) {
  sim::SimulatedTrisk body(model);
  add_ten_objects(body.scene());
  std::shared_ptr<behaviors::Trisk> trisk;  // outlives the engine
  Engine engine;
  engine.attach(&body);
  if (with_vision) trisk = behaviors::start_trisk(engine, body.robot(), behaviors_dir());
  auto run_for = [&](double sim_s) {
    const auto start = Clock::now();
    for (int i = 0; i < static_cast<int>(sim_s * 100); ++i) engine.tick();
    return elapsed_ns(start) / 1e6;
  };
  Run r;
  r.first_ms = run_for(kFirstS);
  r.steady_ms = run_for(kSteadyS);
  for (const auto& [id, s] : engine.belief().schemas()) r.schemas += s.type == SchemaType::Object;
  return r;
}

}  // namespace

int bench_perception(std::span<const std::string_view> args) {
  bool json = false;
  if (const int rc = parse_bench_args(args, "perception", kUsage, json); rc >= 0) return rc;
  const hal::RobotModel model = hal::RobotModel::load(model_path());
  const vision::ColorModel colors =
      vision::ColorModel::load(behaviors_dir() + "/vision/colors.train");
  const double small = segment_ms(model, colors, 320, 240);
  const double large = segment_ms(model, colors, 640, 480);
  const double shape = shape_ms(model, colors);
  const double meanshift = meanshift_ms(model, colors);
  Run with{1e300, 1e300}, without{1e300, 1e300};
  for (int i = 0; i < 3; ++i) {
    const Run a = run_scene(model, true), b = run_scene(model, false);
    with = {std::min(with.first_ms, a.first_ms), std::min(with.steady_ms, a.steady_ms), a.schemas};
    without = {std::min(without.first_ms, b.first_ms), std::min(without.steady_ms, b.steady_ms)};
  }
  const std::size_t schemas = with.schemas;
  const double perception = std::max(0.0, with.steady_ms - without.steady_ms) / kSteadyS;
  const double first = std::max(0.0, with.first_ms - without.first_ms) / kFirstS;
  if (json) {
    std::printf(
        "{\"segment_ms_320x240\": %.3f, \"segment_ms_640x480\": %.3f, \"meanshift_ms\": %.3f, "
        "\"shape_ms\": %.3f, "
        "\"perception_ms_per_sim_s\": %.2f, \"perception_ms_per_sim_s_first_5s\": %.2f, "
        "\"schemas\": %zu}\n",
        small, large, meanshift, shape, perception, first, schemas);
  } else {
    std::printf("segment 320x240     %8.3f ms a frame\n", small);
    std::printf("segment 640x480     %8.3f ms a frame\n", large);
    std::printf("mean-shift step     %8.3f ms\n", meanshift);
    std::printf("shape recognition   %8.3f ms\n", shape);
    std::printf("perception          %8.2f ms per simulated second (%zu object schemas)\n",
                perception, schemas);
    std::printf(
        "  the first 5 s     %8.2f ms per simulated second (schemas made, shapes settled)\n",
        first);
  }
  return schemas == 10 ? 0 : 1;
}

}  // namespace osm::cli
