// thesis §4.4.1, §4.5.1: the arm's host process — forward kinematics, the Jacobian and inverse
// kinematics of a serial chain read from the robot's URDF model (Debian's liburdfdom), in Eigen.
// The same model drives the physics scene, so what the kinematics predicts is what the body does.
//
// Inverse kinematics is damped least squares (Levenberg–Marquardt) on the position and
// orientation error, with joint limits enforced at every step and a fixed, deterministic list of
// restarts when a seed converges to a local minimum.
#pragma once
#include <Eigen/Geometry>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/base/errors.hpp"

namespace urdf {
class ModelInterface;
class Pose;
}  // namespace urdf

namespace osm::hal {

using Pose = Eigen::Isometry3d;

// A robot model that could not be read: the message names the file (and the link or joint).
class ModelError : public osm::RuntimeError {
 public:
  using osm::RuntimeError::RuntimeError;
};

struct ChainJoint {
  std::string name;
  Pose origin = Pose::Identity();  // from the parent link's frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  bool movable = false;
  bool continuous = false;      // turns without limit: angles wrap to [-pi, pi]
  double lower = 0, upper = 0;  // radians
  double max_velocity = 0, max_effort = 0;
  // The mass carried rigidly by the joint's child frame — the child link and, lumped at zero
  // angles, every branch hanging off it that the chain does not follow (a hand's fingers).
  double mass = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      // in the child frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // the child link's own, about `com`
};

struct IkOptions {
  double position_tolerance = 1e-4;     // m
  double orientation_tolerance = 1e-3;  // rad
  double orientation_weight = 0.3;      // m per rad in the error norm
  int max_iterations = 200;
  bool orientation = true;  // false: position only
};

struct IkResult {
  std::vector<double> q;
  double position_error = 0;     // m
  double orientation_error = 0;  // rad
  int iterations = 0;
  bool converged = false;
};

// At most this many movable joints in a chain, so that per-tick dynamics (the torque residual
// of every tick) work in fixed-capacity vectors and allocate nothing.
inline constexpr int kMaxChainDof = 12;
using ChainVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxChainDof, 1>;

class Chain {
 public:
  // The joints from `base` down to `tip`; throws ModelError naming what is missing (or a chain
  // of more than kMaxChainDof movable joints).
  static Chain from_model(const urdf::ModelInterface& model, const std::string& base,
                          const std::string& tip, const std::string& source);

  std::size_t dof() const { return dof_; }
  const std::vector<ChainJoint>& joints() const { return joints_; }  // fixed ones included
  std::vector<std::string> movable_names() const;

  Pose forward(std::span<const double> q) const;
  // The frame after each joint (fixed ones included), in the base frame.
  std::vector<Pose> frames(std::span<const double> q) const;
  Eigen::Matrix<double, 6, Eigen::Dynamic> jacobian(std::span<const double> q) const;
  // The torque each movable joint must spend to give the chain the joint accelerations `qdd`
  // against gravity (-z, 9.81 m/s²), in the sign convention of the joint axis: the masses'
  // weight and inertia and the links' rotational inertia (velocity-product terms neglected).
  // With `qdd` empty, the torque that holds the chain still.
  ChainVector joint_torques(std::span<const double> q, std::span<const double> qdd = {}) const;
  IkResult inverse(const Pose& target, std::span<const double> seed,
                   const IkOptions& options = {}) const;
  // Joint angles within limits (continuous joints wrapped).
  std::vector<double> clamp(std::span<const double> q) const;

 private:
  IkResult solve_from(const Pose& target, std::vector<double> q, const IkOptions& options) const;

  std::vector<ChainJoint> joints_;
  std::size_t dof_ = 0;
};

// The robot's URDF model, parsed once.
class RobotModel {
 public:
  static RobotModel load(const std::string& path);
  // From URDF text; `source` names it in errors (ModelError).
  static RobotModel parse(const std::string& text, const std::string& source);
  const urdf::ModelInterface& urdf() const { return *model_; }
  const std::string& path() const { return path_; }
  Chain chain(const std::string& base, const std::string& tip) const;

 private:
  std::shared_ptr<urdf::ModelInterface> model_;
  std::string path_;
};

// A URDF origin as an Eigen pose.
Pose from_urdf(const urdf::Pose& p);

// Orientation error as a rotation vector (axis × angle) taking `from` to `to`.
Eigen::Vector3d rotation_error(const Eigen::Matrix3d& from, const Eigen::Matrix3d& to);

}  // namespace osm::hal
