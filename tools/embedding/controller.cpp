// OSM in a robot controller (docs/embedding.md): the engine at 100 Hz on the wall clock, fed
// sensor snapshots (hal/snapshot_body.hpp). usage: controller [SECONDS] [REQUEST]
#include <chrono>
#include <cstdio>
#include <thread>

#include "behaviors/data_dir.hpp"
#include "behaviors/trisk.hpp"
#include "engine/planning/planning.hpp"
#include "hal/snapshot_body.hpp"
#include "sim/hardware.hpp"

int main(int argc, char** argv) try {
  using namespace osm;
  const auto data = behaviors::data_dir();  // where `meson install` put share/osm
  const int ticks = 100 * (argc > 1 ? std::atoi(argv[1]) : 20);
  const hal::RobotModel model = hal::RobotModel::load(data + "/sim/models/trisk.urdf");
  sim::TriskHardware robot(model);  // the robot's drivers: here, the simulator's
  for (auto [color, y] : {std::pair{"red", 0.1}, {"green", -0.1}})
    robot.scene().add_object({.id = color, .color = color, .at = {0.45, y}});
  hal::SnapshotBody body(model, robot.devices().camera.intrinsics());
  Engine engine;
  engine.attach(&body);
  Planning planning(engine);
  behaviors::start_trisk(engine, body.robot(), data + "/behaviors", &planning,
                         {"collision", "social"});
  hal::SensorSnapshot snapshot = hal::sized_snapshot(model);
  auto next = std::chrono::steady_clock::now();
  int late = 0;
  for (Tick t = 0; t < ticks; ++t) {
    robot.sense(t);  // the drivers' readings, into the snapshot
    hal::read(robot.devices(), snapshot.frame.taken, snapshot);
    if (t == 300) snapshot.heard.push_back(argc > 2 ? argv[2] : "touch the red block");
    body.feed(snapshot);
    engine.tick();
    for (const auto& s : body.commands().said) std::printf("%.2f s: %s\n", t * .01, s.c_str());
    hal::send(body.commands(), robot.devices());  // the tick's commands, to the drivers
    robot.step();
    late += std::chrono::steady_clock::now() > (next += std::chrono::milliseconds(10));
    std::this_thread::sleep_until(next);
  }
  std::printf("%d ticks at 100 Hz, %d late; objects:", ticks, late);
  for (const auto& [id, s] : engine.belief().schemas())
    if (s.type == SchemaType::Object)
      std::printf(" %s;", behaviors::describe(engine.belief(), s).c_str());
  std::printf("\n");
} catch (const std::exception& e) {  // no data, a bad model: say which, and exit 2
  return std::fprintf(stderr, "%s: %s\n", argv[0], e.what()), 2;
}
