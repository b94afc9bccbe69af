// `osm bench sim`: what the simulated body costs (thesis §4.1, §4.4).
//
//  physics_ms_per_sim_s   wall milliseconds for one simulated second of the ODE scene (the robot
//                         and three objects, 2 ms steps), arm at rest
//  render_ms_320x240      one camera frame of that scene, at each resolution
//  render_ms_640x480
//  real_time_factor       simulated over wall time of a scripted pick-and-place through the HAL,
//                         ticked by the engine: physics, the arm's and hand's host processes, and
//                         the camera at 10 frames a second (320x240)
//  pick_and_place_ok      the block ended within 3 cm of the place point, on the table
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <utility>

#include "engine/core/engine.hpp"
#include "sim/trisk.hpp"
#include "tools/cli/commands.hpp"
#include "tools/cli/data.hpp"
#include "tools/cli/timing.hpp"

namespace osm::cli {
namespace {

constexpr const char* kUsage =
    "usage: osm bench sim [--json]\n"
    "\n"
    "Measures the simulated body: physics per simulated second, one camera frame at 320x240\n"
    "and 640x480, and the real-time factor of a scripted pick-and-place through the HAL.\n"
    "  --json   print one JSON object instead of a table\n";

void add_objects(sim::Scene& scene) {
  scene.add_object({.id = "block",
                    .size = {0.05, 0.05, 0.05},
                    .color = "green",
                    .mass = 0.1,
                    .at = {0.45, 0.0}});
  scene.add_object({.id = "ball",
                    .shape = sim::Shape::Sphere,
                    .size = {0.035, 0, 0},
                    .color = "red",
                    .mass = 0.2,
                    .at = {0.55, 0.20}});
  scene.add_object({.id = "can",
                    .shape = sim::Shape::Cylinder,
                    .size = {0.03, 0, 0.1},
                    .color = "blue",
                    .mass = 0.3,
                    .at = {0.35, 0.25}});
}

double physics_ms_per_sim_s(const hal::RobotModel& model) {
  return best_of(3,
                 [&] {
                   sim::Scene scene(model);
                   add_objects(scene);
                   const int steps = static_cast<int>(std::lround(1.0 / scene.config().step_s));
                   const auto start = Clock::now();
                   for (int i = 0; i < steps; ++i) scene.step();
                   return elapsed_ns(start);
                 }) /
         1e6;
}

double render_ms(const hal::RobotModel& model, int width, int height) {
  sim::Scene scene(model);
  add_objects(scene);
  scene.actuator("neck_tilt").target = hal::kLookAtTable[1];
  for (int i = 0; i < 1000; ++i) scene.step();
  const sim::Renderer renderer({.width = width, .height = height});
  std::mt19937_64 rng(1);
  constexpr int kFrames = 20;
  return best_of(3,
                 [&] {
                   const auto start = Clock::now();
                   for (int i = 0; i < kFrames; ++i) {
                     renderer.render(scene, scene.link_pose("camera"), i, rng);
                   }
                   return elapsed_ns(start) / kFrames;
                 }) /
         1e6;
}

struct PickAndPlace {
  double real_time_factor = 0;
  std::string failure;  // empty: the block was placed
};

// Each step is a HAL command, run until it is no longer running; a failed step ends the run.
PickAndPlace pick_and_place(const hal::RobotModel& model) {
  sim::SimulatedTrisk trisk(model);
  add_objects(trisk.scene());
  Engine engine;
  engine.attach(&trisk);
  const Eigen::Vector2d from(0.45, 0.0), to(0.45, -0.20);
  auto above = [](const Eigen::Vector2d& p, double z) {
    return hal::from_above({p.x(), p.y(), z});
  };
  hal::Arm& arm = trisk.arm();
  hal::Hand& hand = trisk.hand();
  const std::pair<const char*, std::function<const hal::CommandState&()>> steps[] = {
      {"look at the table",
       [&]() -> auto& {return trisk.neck().move_joints({hal::kLookAtTable[0], hal::kLookAtTable[1]},
                                                       milliseconds(800));
}
}  // namespace
, {"open", [&]() -> auto& {return hand.open();
}  // namespace osm::cli
}
, {"reach", [&]() -> auto& {return arm.move_to(above(from, 0.16), milliseconds(1500));
}
}
, {"descend", [&]() -> auto& {return arm.move_to(above(from, 0.04), milliseconds(1000));
}
}
, {"grasp", [&]() -> auto& {return hand.close(4.0);
}
}
, {"lift", [&]() -> auto& {return arm.move_to(above(from, 0.16), milliseconds(1000));
}
}
, {"carry", [&]() -> auto& {return arm.move_to(above(to, 0.16), milliseconds(1500));
}
}
, {"lower", [&]() -> auto& {return arm.move_to(above(to, 0.045), milliseconds(1000));
}
}
, {"release", [&]() -> auto& {return hand.open();
}
}
, {"withdraw", [&]() -> auto& {return arm.move_to(above(to, 0.16), milliseconds(1000));
}
}
,
}
;
PickAndPlace result;
const auto start = Clock::now();
engine.tick();
for (const auto& [name, command] : steps) {
  const hal::CommandState& c = command();
  for (int i = 0; i < 1000 && c.running(); ++i) engine.tick();
  if (!c.done()) {
    result.failure = std::string(name) + ": " + c.reason;
    break;
  }
}
const double wall_s = elapsed_ns(start) / 1e9;
result.real_time_factor = static_cast<double>(engine.now() * trisk.tick()) / 1e6 / wall_s;
const Eigen::Vector3d at = trisk.scene().object("block")->pose.translation();
if (result.failure.empty() && ((at.head<2>() - to).norm() > 0.03 || at.z() > 0.04)) {
  char where[96];
  std::snprintf(where, sizeof where, "the block ended at (%.3f, %.3f, %.3f)", at.x(), at.y(),
                at.z());
  result.failure = where;
}
return result;
}

}  // namespace

int bench_sim(std::span<const std::string_view> args) {
  bool json = false;
  if (const int rc = parse_bench_args(args, "sim", kUsage, json); rc >= 0) return rc;
  const hal::RobotModel model = hal::RobotModel::load(model_path());
  const double physics = physics_ms_per_sim_s(model);
  const double small = render_ms(model, 320, 240);
  const double large = render_ms(model, 640, 480);
  const PickAndPlace pick = pick_and_place(model);
  if (json) {
    std::printf(
        "{\"physics_ms_per_sim_s\": %.2f, \"render_ms_320x240\": %.3f, "
        "\"render_ms_640x480\": %.3f, \"real_time_factor\": %.1f, \"pick_and_place_ok\": %s}\n",
        physics, small, large, pick.real_time_factor, pick.failure.empty() ? "true" : "false");
  } else {
    std::printf("physics             %8.2f ms per simulated second\n", physics);
    std::printf("render 320x240      %8.3f ms a frame\n", small);
    std::printf("render 640x480      %8.3f ms a frame\n", large);
    std::printf("pick-and-place      %8.1f x real time (%s)\n", pick.real_time_factor,
                pick.failure.empty() ? "block placed" : "FAILED");
  }
  if (!pick.failure.empty())
    std::fprintf(stderr, "osm bench sim: pick-and-place failed at %s\n", pick.failure.c_str());
  return pick.failure.empty() ? 0 : 1;
}

}  // namespace osm::cli
