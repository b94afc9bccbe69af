// `osm bench perception`: what seeing costs (thesis §4.5.2, §4.7.2), on a ten-object scene.
//
//  segment_ms_320x240        classifying and segmenting one rendered frame, at each size
//  segment_ms_640x480
//  perception_ms_per_sim_s   the vision behaviors' share of the tick (segmentation, trackers,
//                            categorisers, transforms, body schemas) per simulated second at
//                            10 frames a second: a run with them less the same run without
//  schemas                   object schemas at the end of that run (10 expected)
#include <cstdio>
#include <memory>
#include <string>

#include "behaviors/trisk.hpp"
#include "behaviors/vision/segmenter.hpp"
#include "sim/trisk.hpp"
#include "tools/cli/commands.hpp"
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

double segment_ms(const hal::RobotModel& model, const vision::ColorModel& colors, int width,
                  int height) {
  sim::Scene scene(model);
  add_ten_objects(scene);
  scene.actuator("neck_tilt").target = hal::kLookAtTable[1];
  scene.actuator("shoulder_yaw").target = hal::kArmHome[0];
  for (int i = 0; i < 1000; ++i) scene.step();
  const sim::Renderer renderer({.width = width, .height = height});
  std::mt19937_64 rng(1);
  const hal::Frame frame = renderer.render(scene, scene.link_pose("camera"), 0, rng);
  vision::Segmenter segmenter(colors);
  constexpr int kFrames = 50;
  return best_of(3,
                 [&] {
                   const auto start = Clock::now();
                   for (int i = 0; i < kFrames; ++i) segmenter.segment(frame);
                   return elapsed_ns(start) / kFrames;
                 }) /
         1e6;
}

struct Run {
  double wall_ms = 0;
  std::size_t schemas = 0;
};

Run run_scene(const hal::RobotModel& model, bool with_vision, double sim_s) {
  sim::SimulatedTrisk body(model);
  add_ten_objects(body.scene());
  std::shared_ptr<behaviors::Trisk> trisk;  // outlives the engine
  Engine engine;
  engine.attach(&body);
  if (with_vision) trisk = behaviors::start_trisk(engine, body.robot(), OSM_TRAINING_DIR);
  const auto ticks = static_cast<int>(sim_s * 100);
  const auto start = Clock::now();
  for (int i = 0; i < ticks; ++i) engine.tick();
  Run r{elapsed_ns(start) / 1e6, 0};
  for (const auto& [id, s] : engine.belief().schemas()) r.schemas += s.type == SchemaType::Object;
  return r;
}

}  // namespace

int bench_perception(std::span<const std::string_view> args) {
  bool json = false;
  if (const int rc = parse_bench_args(args, "perception", kUsage, json); rc >= 0) return rc;
  const hal::RobotModel model = hal::RobotModel::load(OSM_MODEL_PATH);
  const vision::ColorModel colors = vision::ColorModel::load(OSM_TRAINING_DIR "/colors.train");
  const double small = segment_ms(model, colors, 320, 240);
  const double large = segment_ms(model, colors, 640, 480);
  constexpr double kSimS = 10;
  double with_ms = 1e300, without_ms = 1e300;
  std::size_t schemas = 0;
  for (int i = 0; i < 3; ++i) {
    const Run a = run_scene(model, true, kSimS);
    with_ms = std::min(with_ms, a.wall_ms);
    schemas = a.schemas;
    without_ms = std::min(without_ms, run_scene(model, false, kSimS).wall_ms);
  }
  const double perception = std::max(0.0, with_ms - without_ms) / kSimS;
  if (json) {
    std::printf(
        "{\"segment_ms_320x240\": %.3f, \"segment_ms_640x480\": %.3f, "
        "\"perception_ms_per_sim_s\": %.2f, \"schemas\": %zu}\n",
        small, large, perception, schemas);
  } else {
    std::printf("segment 320x240     %8.3f ms a frame\n", small);
    std::printf("segment 640x480     %8.3f ms a frame\n", large);
    std::printf("perception          %8.2f ms per simulated second (%zu object schemas)\n",
                perception, schemas);
  }
  return schemas == 10 ? 0 : 1;
}

}  // namespace osm::cli
