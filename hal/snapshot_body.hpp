// thesis §4.4: the body of a controller that does its own device input and output — the way
// OSM is embedded in a robot controller. Each cycle the controller fills a SensorSnapshot from
// its drivers (joint states, fingertip wrenches, the newest camera frame, what the person said),
// feeds it, calls Engine::tick, and sends the Commands the tick produced (joint targets with
// effort caps for the arm, the hand and the neck; what the robot says). Under the snapshot the
// host processes (trisk_body.hpp) run as they do over the simulator.
//
//   hal::SnapshotBody body(model, camera_intrinsics);
//   engine.attach(&body);
//   auto trisk = behaviors::start_trisk(engine, body.robot(), data, &planning);
//   for (;;) { body.feed(read_my_robot()); engine.tick(); send_to_my_robot(body.commands()); }
//
// Feeding and collecting copy into buffers sized once, so a steady cycle allocates nothing.
#pragma once
#include <string>
#include <vector>

#include "hal/device_interfaces.hpp"
#include "hal/snapshot.hpp"
#include "hal/trisk_body.hpp"

namespace osm::hal {

// A snapshot with every joint state sized for `model`.
SensorSnapshot sized_snapshot(const RobotModel& model);

// For a bridge between processes (the ROS backend, the embedding example): reads devices that
// already implement the HAL into a snapshot (a frame only if one was taken after `seen`), and
// sends commands to them (an empty joint command is not sent).
void read(const TriskDevices& devices, Tick seen, SensorSnapshot& into);
void send(const Commands& commands, const TriskDevices& devices);

class SnapshotBody : public Body {
 public:
  SnapshotBody(const RobotModel& model, Intrinsics camera, SimTime tick = milliseconds(10));
  SnapshotBody(const SnapshotBody&) = delete;
  SnapshotBody& operator=(const SnapshotBody&) = delete;

  // This cycle's readings, before Engine::tick; a LogicError names a joint state of
  // the wrong size.
  void feed(const SensorSnapshot& snapshot);
  // What the last tick commanded, after Engine::tick; nothing before a snapshot is fed.
  const Commands& commands() const { return commands_; }
  Robot robot() { return body_.robot(); }

  void sense(Tick now) override;
  void actuate(Tick now) override;

 private:
  static SensorSnapshot unread(const RobotModel& model);

  class Joints : public JointDevice {
   public:
    Joints(JointState& in, JointCommand& out) : in_(in), out_(out) {}
    std::size_t size() const override { return in_.q.size(); }
    void read(std::span<double> q, std::span<double> qd, std::span<double> tau) const override;
    void command(std::span<const double> target, std::span<const double> max_effort) override;
    void heading(std::span<const double> goal, SimTime in) override;

   private:
    const JointState& in_;
    JointCommand& out_;
  };
  class Touch : public TouchDevice {
   public:
    explicit Touch(const SensorSnapshot& in) : in_(in) {}
    FingertipReading fingertip(int finger) const override;

   private:
    const SensorSnapshot& in_;
  };
  class Camera : public CameraDevice {
   public:
    Camera(const SensorSnapshot& in, Intrinsics intrinsics) : in_(in), intrinsics_(intrinsics) {}
    Intrinsics intrinsics() const override { return intrinsics_; }
    const Frame* frame(Tick after) const override;

   private:
    const SensorSnapshot& in_;
    Intrinsics intrinsics_;
  };
  class Speech : public SpeechDevice {
   public:
    Speech(SensorSnapshot& in, Commands& out) : in_(in), out_(out) {}
    std::vector<std::string> heard() override;
    void say(const std::string& text) override { out_.said.push_back(text); }

   private:
    SensorSnapshot& in_;
    Commands& out_;
  };

  SensorSnapshot snapshot_;
  Commands commands_;
  Joints arm_, hand_, neck_;
  Touch touch_;
  Camera camera_;
  Speech speech_;
  TriskBody body_;
};

}  // namespace osm::hal
