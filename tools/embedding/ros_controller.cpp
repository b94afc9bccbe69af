// OSM in the controller of a robot that speaks ROS 1 (docs/ros.md): the engine at 100 Hz on the
// wall clock, its body the robot's topics (hal/ros/ros_body.hpp). usage: ros_controller [SECONDS]
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

#include "behaviors/data_dir.hpp"
#include "behaviors/trisk.hpp"
#include "engine/planning/planning.hpp"
#include "hal/ros/ros_body.hpp"

int main(int argc, char** argv) try {
  using namespace osm;
  const std::string data = behaviors::data_dir();  // where `meson install` put share/osm
  const int ticks = 100 * (argc > 1 ? std::atoi(argv[1]) : 20);
  const hal::RobotModel model = hal::RobotModel::load(data + "/sim/models/trisk.urdf");
  const hal::ros::Wait wait(10'000);
  const hal::ros::Graph graph("trisk_engine", wait);  // ROS_MASTER_URI, ROS_IP
  hal::ros::RobotEnd robot(hal::ros::load_topics(data + "/hal/ros/topics.yaml"),
                           hal::joint_names(model), milliseconds(10));
  hal::ros::RosBody body(model, robot, robot.camera(wait), hal::ros::Pace::FreeRunning);
  Engine engine;
  engine.attach(&body);
  Planning planning(engine);
  behaviors::start_trisk(engine, body.robot(), data + "/behaviors", &planning,
                         {"collision", "social"});
  auto next = std::chrono::steady_clock::now();
  int late = 0;
  for (Tick t = 0; t < ticks; ++t) {
    engine.tick();  // the newest readings in, this tick's commands out
    late += std::chrono::steady_clock::now() > (next += std::chrono::milliseconds(10));
    std::this_thread::sleep_until(next);
  }
  std::printf("%d ticks at 100 Hz, %d late; objects:", ticks, late);
  for (const auto& [id, s] : engine.belief().schemas())
    if (s.type == SchemaType::Object)
      std::printf(" %s;", behaviors::describe(engine.belief(), s).c_str());
  std::printf("\n");
} catch (const std::exception& e) {  // no data, a bad model: say which, exit 2
  std::fprintf(stderr, "%s: %s\n", argv[0], e.what());
  return 2;
}
