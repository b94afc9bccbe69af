// The run recorded as a ROS bag — see bag.hpp.
#include "tools/report/bag.hpp"

#include "hal/snapshot_body.hpp"
#include "sim/scenario_run.hpp"

namespace osm::report {
namespace {

template <std::size_t N>
void copy(const std::array<double, N>& from, std::vector<double>& to) {
  to.assign(from.begin(), from.end());
}

}  // namespace

BagRecording::BagRecording(const std::string& path, const hal::RobotModel& model,
                           const hal::ros::RosTopics& topics, SimTime tick,
                           const std::string& colors, const hal::ros::BagOptions& options)
    : bag_(path, topics, hal::joint_names(model), tick, options),
      links_(model, hal::joint_names(model)),
      snapshot_(hal::sized_snapshot(model)),
      tick_(tick),
      markers_(colors) {}

void BagRecording::record(const Traced& e) {
  markers_.noticed(e);
  // Only what the bag tells: the robot's hearing and the narrative's events.
  if (const auto* a = std::get_if<events::HistoryAttribute>(&e.event)) {
    const auto* words = std::get_if<std::string>(a->value);
    if (a->field == "heard" && words != nullptr) bag_.heard(e.tick, *words);
    return;
  }
  const std::optional<std::string> line = sim::narrative(e.tick, e.event, tick_);
  if (!line) return;
  const std::string text = line->substr(line->find("] ") + 2);  // without the time stamp
  const EventKind kind = kind_of(e.event);
  const auto* outcome = std::get_if<events::HistoryOutcome>(&e.event);
  const bool warn = kind == EventKind::PlanUnplannable || (outcome != nullptr && !outcome->ok);
  bag_.log(e.tick, name(kind).starts_with("plan.") ? "planner" : "behaviors", text, warn);
}

void BagRecording::ticked(const Engine& engine, const hal::Robot& robot) {
  now_ = engine.now();
  for (auto [arm, into] : {std::pair{&robot.arm, &snapshot_.arm}, {&robot.neck, &snapshot_.neck}}) {
    into->q = arm->positions();
    into->qd = arm->velocities();
    into->tau = arm->torques();
  }
  copy(robot.hand.positions(), snapshot_.hand.q);
  copy(robot.hand.velocities(), snapshot_.hand.qd);
  copy(robot.hand.torques(), snapshot_.hand.tau);
  for (int f = 0; f < 3; ++f) {
    snapshot_.fingertips[static_cast<std::size_t>(f)] = robot.touch.fingertip(f);
  }
  if (const hal::Frame* frame = robot.camera.frame(snapshot_.frame.taken)) snapshot_.frame = *frame;
  bag_.readings(now_, snapshot_, links_.pose(snapshot_), robot.camera.intrinsics());
  for (auto [targets, efforts, into] :
       {std::tuple{robot.arm.targets(), robot.arm.efforts(), &commands_.arm},
        {robot.hand.targets(), robot.hand.efforts(), &commands_.hand},
        {robot.neck.targets(), robot.neck.efforts(), &commands_.neck}}) {
    into->target.assign(targets.begin(), targets.end());
    into->max_effort.assign(efforts.begin(), efforts.end());
  }
  bag_.commands(now_, commands_);
  if (markers_.due(now_)) bag_.belief(now_, markers_.of(engine));
}

void BagRecording::said(const std::string& text, double) { bag_.said(now_, text); }

void BagRecording::finish() { bag_.close(); }

}  // namespace osm::report
