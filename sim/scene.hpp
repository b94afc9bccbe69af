// thesis §4.1: the simulated world — an ODE physics scene with the table, Trisk built from its
// URDF model (bodies, hinges, limits, masses), and the scenario's objects. Joints are driven to
// position targets by ODE's joint motors with a velocity-limited proportional law and an effort
// cap (the arm's PID loop of §4.4.1); the torque each joint spends is read back from joint
// feedback; fingertip contact forces come from contact-joint feedback, so a grasp holds or slips
// by friction alone.
//
// Determinism: one thread, a simple space (geoms collide in creation order), dRandSetSeed at
// construction, fixed step. Two scenes built and driven alike reach bit-identical states
// (state_hash()).
//
// Only the simulator and scenario checks see this class; the robot sees it through hal/.
#pragma once
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/base/errors.hpp"
#include "hal/kinematics.hpp"
#include "hal/workcell.hpp"

namespace osm::sim {

// An apple is a sphere to the physics and two-lobed to the camera.
enum class Shape { Box, Sphere, Cylinder, Apple };

struct ObjectSpec {
  std::string id;
  Shape shape = Shape::Box;
  Eigen::Vector3d size{0.05, 0.05,
                       0.05};  // box: edges; sphere: radius in x; cylinder: radius, -, length
  std::string color = "red";
  double mass = 0.1;              // kg
  double friction = 0.8;          // Coulomb coefficient
  Eigen::Vector2d at{0.45, 0.0};  // on the table top
  double yaw = 0;
  double bottom = 0;  // m: its bottom's height above the table top (resting on another object)
  std::string on{};   // the object it rests on (a scenario's `on:`): at its x, y, on its top
};

// The room's floor, this far below the table top (m): what falls off the table comes to rest
// there.
inline constexpr double kFloorHeight = -0.75;

// How high an object stands: a box's height, a cylinder's length, a ball's diameter.
double height_of(const ObjectSpec& spec);
// Where the lowest point of an object posed so is (m above the table top).
double lowest_point(const ObjectSpec& spec, const Eigen::Isometry3d& pose);
// `top` placed resting on `base`, which stands at `base_at` with its bottom at `base_bottom`.
ObjectSpec resting_on(ObjectSpec top, const ObjectSpec& base, const Eigen::Vector2d& base_at,
                      double base_bottom);

struct SceneConfig {
  double step_s = 0.002;  // physics step
  int solver_iterations = 20;
  std::uint32_t seed = 1;
  double finger_friction = 1.0;
  double table_friction = 0.6;                                 // the fixtures'
  std::vector<hal::Fixture> fixtures = hal::trisk_workcell();  // static boxes: table, equipment
};

// A named hinge of the robot, driven towards `target` at most `max_velocity`, with at most
// `max_effort` torque.
struct Actuator {
  std::string name;
  double target = 0;
  double max_velocity = 1;
  double max_effort = 1;
  double gain = 20;  // 1/s: commanded velocity per radian of error
};

// The contacts on one fingertip link this step: total force on the finger (N, world frame) and
// the force-weighted contact point.
struct FingerContact {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  bool touching = false;
  std::vector<std::string> objects;  // ids of the objects it touches
};

// ODE's own errors (a bad argument, an internal inconsistency), and a physics that diverged (an
// object faster than anything on the table moves): the run stops with what happened.
class PhysicsError : public osm::RuntimeError {
 public:
  using osm::RuntimeError::RuntimeError;
};

class Scene {
 public:
  Scene(const hal::RobotModel& model, SceneConfig config = {});
  ~Scene();
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  void add_object(const ObjectSpec& spec);  // a LogicError for a duplicate id
  void remove_object(const std::string& id);
  void set_object_pose(const std::string& id, const Eigen::Vector3d& at, double yaw);
  void set_object_velocity(const std::string& id, const Eigen::Vector3d& v);
  // The first two objects that overlap by more than `depth` (m), if any: placed so at the start
  // of a scene, the physics would throw them apart. `with`: only pairs with that object.
  struct Overlap {
    std::string a, b;
    double depth = 0;
  };
  std::optional<Overlap> overlap(double depth, const std::string& with = "") const;

  // One physics step.
  void step();
  double time() const { return steps_ * config_.step_s; }
  std::int64_t steps() const { return steps_; }
  const SceneConfig& config() const { return config_; }

  // --- the robot's joints, by URDF joint name
  Actuator& actuator(const std::string& joint);
  double angle(const std::string& joint) const;
  double rate(const std::string& joint) const;
  double torque(const std::string& joint) const;  // about the joint axis, from joint feedback
  const std::vector<std::string>& joint_names() const { return joint_names_; }
  Eigen::Isometry3d link_pose(const std::string& link) const;  // the URDF link frame
  // The robot's collision boxes: link, edges, and pose in the link's frame (for the renderer
  // and the collision volumes).
  struct LinkBox {
    std::string link;
    Eigen::Vector3d size;
    Eigen::Isometry3d offset;
  };
  const std::vector<LinkBox>& link_boxes() const { return link_boxes_; }

  // --- touch
  const FingerContact& finger_contact(int finger) const { return fingers_.at(finger); }  // 0..2

  // --- ground truth, for the renderer and scenario checks only
  struct ObjectState {
    ObjectSpec spec;
    Eigen::Isometry3d pose;
    Eigen::Vector3d velocity;
  };
  std::vector<ObjectState> objects() const;
  std::optional<ObjectState> object(const std::string& id) const;
  // Objects the hand (palm or fingers) touched this step.
  const std::vector<std::string>& hand_contacts() const { return hand_contacts_; }
  // Every (robot link, object) pair in contact this step.
  const std::vector<std::pair<std::string, std::string>>& robot_contacts() const {
    return robot_contacts_;
  }

  // FNV-1a over every body's position, orientation and velocities, in creation order.
  std::uint64_t state_hash() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  SceneConfig config_;
  std::int64_t steps_ = 0;
  std::vector<std::string> joint_names_;
  std::vector<LinkBox> link_boxes_;
  std::array<FingerContact, 3> fingers_;
  std::vector<std::string> hand_contacts_;
  std::vector<std::pair<std::string, std::string>> robot_contacts_;
};

}  // namespace osm::sim
