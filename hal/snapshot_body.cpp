// The body of a controller that does its own device input and output — see snapshot_body.hpp.
#include "hal/snapshot_body.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/base/errors.hpp"

namespace osm::hal {
namespace {

JointState sized_state(std::size_t n) {
  return {std::vector<double>(n), std::vector<double>(n), std::vector<double>(n)};
}

// Copies into `to`, keeping its storage (no allocation once the sizes agree).
void copy(const std::vector<double>& from, std::vector<double>& to) {
  to.assign(from.begin(), from.end());
}

void copy_state(const char* device, const JointState& from, JointState& to) {
  const std::size_t n = to.q.size();
  if (from.q.size() != n || from.qd.size() != n || from.tau.size() != n) {
    throw LogicError(std::string("sensor snapshot: the ") + device + " has " + std::to_string(n) +
                     " joints; its state has " + std::to_string(from.q.size()) + " positions, " +
                     std::to_string(from.qd.size()) + " velocities and " +
                     std::to_string(from.tau.size()) + " torques");
  }
  copy(from.q, to.q);
  copy(from.qd, to.qd);
  copy(from.tau, to.tau);
}

void read_joints(JointDevice& device, JointState& into) {
  const std::size_t n = device.size();
  into.q.resize(n);
  into.qd.resize(n);
  into.tau.resize(n);
  device.read(into.q, into.qd, into.tau);
}

}  // namespace

SensorSnapshot sized_snapshot(const RobotModel& model) {
  const JointNames names = joint_names(model);
  SensorSnapshot s;
  s.arm = sized_state(names.arm.size());
  s.hand = sized_state(names.hand.size());
  s.neck = sized_state(names.neck.size());
  return s;
}

void read(const TriskDevices& devices, Tick seen, SensorSnapshot& into) {
  read_joints(devices.arm, into.arm);
  read_joints(devices.hand, into.hand);
  read_joints(devices.neck, into.neck);
  for (int f = 0; f < 3; ++f)
    into.fingertips[static_cast<std::size_t>(f)] = devices.touch.fingertip(f);
  if (const Frame* frame = devices.camera.frame(seen)) {
    into.frame.width = frame->width;
    into.frame.height = frame->height;
    into.frame.rgb.assign(frame->rgb.begin(), frame->rgb.end());
    into.frame.taken = frame->taken;
  }
  into.heard = devices.speech.heard();
}

void send(const Commands& commands, const TriskDevices& devices) {
  for (auto [command, device] : {std::pair{&commands.arm, &devices.arm},
                                 {&commands.hand, &devices.hand},
                                 {&commands.neck, &devices.neck}}) {
    if (!command->target.empty()) device->command(command->target, command->max_effort);
  }
  for (const std::string& text : commands.said) devices.speech.say(text);
}

SnapshotBody::SnapshotBody(const RobotModel& model, Intrinsics camera, SimTime tick)
    : snapshot_(unread(model)),
      arm_(snapshot_.arm, commands_.arm),
      hand_(snapshot_.hand, commands_.hand),
      neck_(snapshot_.neck, commands_.neck),
      touch_(snapshot_),
      camera_(snapshot_, camera),
      speech_(snapshot_, commands_),
      body_(model, {arm_, hand_, neck_, touch_, camera_, speech_}, tick) {}

// Until the first snapshot, every joint reads "no number": the host processes command nothing.
SensorSnapshot SnapshotBody::unread(const RobotModel& model) {
  SensorSnapshot s = sized_snapshot(model);
  for (JointState* j : {&s.arm, &s.hand, &s.neck}) {
    for (std::vector<double>* v : {&j->q, &j->qd, &j->tau}) std::fill(v->begin(), v->end(), NAN);
  }
  return s;
}

void SnapshotBody::feed(const SensorSnapshot& s) {
  copy_state("arm", s.arm, snapshot_.arm);
  copy_state("hand", s.hand, snapshot_.hand);
  copy_state("neck", s.neck, snapshot_.neck);
  snapshot_.fingertips = s.fingertips;
  if (s.frame.taken > snapshot_.frame.taken) {
    if (s.frame.rgb.size() != static_cast<std::size_t>(s.frame.width) * s.frame.height * 3) {
      throw LogicError("sensor snapshot: a " + std::to_string(s.frame.width) + "×" +
                       std::to_string(s.frame.height) + " frame needs " +
                       std::to_string(s.frame.width * s.frame.height * 3) + " bytes of RGB, not " +
                       std::to_string(s.frame.rgb.size()));
    }
    snapshot_.frame.width = s.frame.width;
    snapshot_.frame.height = s.frame.height;
    snapshot_.frame.rgb.assign(s.frame.rgb.begin(), s.frame.rgb.end());
    snapshot_.frame.taken = s.frame.taken;
  }
  snapshot_.heard.insert(snapshot_.heard.end(), s.heard.begin(), s.heard.end());
}

void SnapshotBody::sense(Tick now) {
  commands_.said.clear();
  body_.sense(now);
}

void SnapshotBody::actuate(Tick now) { body_.actuate(now); }

void SnapshotBody::Joints::read(std::span<double> q, std::span<double> qd,
                                std::span<double> tau) const {
  std::copy(in_.q.begin(), in_.q.end(), q.begin());
  std::copy(in_.qd.begin(), in_.qd.end(), qd.begin());
  std::copy(in_.tau.begin(), in_.tau.end(), tau.begin());
}

void SnapshotBody::Joints::command(std::span<const double> target,
                                   std::span<const double> max_effort) {
  out_.target.assign(target.begin(), target.end());
  out_.max_effort.assign(max_effort.begin(), max_effort.end());
}

void SnapshotBody::Joints::heading(std::span<const double> goal, SimTime in) {
  out_.goal.assign(goal.begin(), goal.end());
  out_.goal_in = in;
}

FingertipReading SnapshotBody::Touch::fingertip(int finger) const {
  return in_.fingertips.at(static_cast<std::size_t>(finger));
}

const Frame* SnapshotBody::Camera::frame(Tick after) const {
  return in_.frame.taken > after ? &in_.frame : nullptr;
}

std::vector<std::string> SnapshotBody::Speech::heard() {
  std::vector<std::string> out;
  out.swap(in_.heard);
  return out;
}

}  // namespace osm::hal
