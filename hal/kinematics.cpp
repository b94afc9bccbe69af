// thesis §4.4.1, §4.5.1 — kinematics of a URDF chain; see kinematics.hpp.
#include "hal/kinematics.hpp"

#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "engine/base/input_file.hpp"

namespace osm::hal {
Pose from_urdf(const urdf::Pose& p) {
  Pose out = Pose::Identity();
  out.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  out.linear() =
      Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).toRotationMatrix();
  return out;
}

namespace {

Pose joint_motion(const ChainJoint& j, double q) {
  Pose m = Pose::Identity();
  if (j.movable) m.linear() = Eigen::AngleAxisd(q, j.axis).toRotationMatrix();
  return m;
}

}  // namespace

Eigen::Vector3d rotation_error(const Eigen::Matrix3d& from, const Eigen::Matrix3d& to) {
  const Eigen::AngleAxisd aa(to * from.transpose());
  return aa.axis() * aa.angle();
}

RobotModel RobotModel::load(const std::string& path) {
  try {
    return parse(read_input(path, 16u << 20, "the robot model"), path);
  } catch (const InputError& e) {
    throw ModelError(e.what());
  }
}

RobotModel RobotModel::parse(const std::string& text, const std::string& source) {
  RobotModel m;
  m.path_ = source;
  m.model_ = urdf::parseURDF(text);
  if (!m.model_) throw ModelError(source + ": not a valid URDF robot model");
  return m;
}

Chain RobotModel::chain(const std::string& base, const std::string& tip) const {
  return Chain::from_model(*model_, base, tip, path_);
}

Chain Chain::from_model(const urdf::ModelInterface& model, const std::string& base,
                        const std::string& tip, const std::string& source) {
  if (!model.getLink(base)) throw ModelError(source + ": no link '" + base + "'");
  urdf::LinkConstSharedPtr link = model.getLink(tip);
  if (!link) throw ModelError(source + ": no link '" + tip + "'");
  Chain chain;
  while (link->name != base) {
    const urdf::JointConstSharedPtr& j = link->parent_joint;
    if (!j) throw ModelError(source + ": link '" + tip + "' does not descend from '" + base + "'");
    ChainJoint cj;
    cj.name = j->name;
    cj.origin = from_urdf(j->parent_to_joint_origin_transform);
    cj.axis = Eigen::Vector3d(j->axis.x, j->axis.y, j->axis.z).normalized();
    cj.movable = j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::CONTINUOUS;
    if (j->type == urdf::Joint::PRISMATIC || j->type == urdf::Joint::FLOATING ||
        j->type == urdf::Joint::PLANAR) {
      throw ModelError(source + ": joint '" + j->name + "' is not revolute or fixed");
    }
    if (cj.movable && j->limits) {
      cj.lower = j->limits->lower;
      cj.upper = j->limits->upper;
      cj.max_velocity = j->limits->velocity;
      cj.max_effort = j->limits->effort;
    }
    if (j->type == urdf::Joint::CONTINUOUS) {
      cj.continuous = true;
      cj.lower = -M_PI;
      cj.upper = M_PI;
    }
    // The child link's mass, plus every branch off it the chain does not follow.
    const std::string next_on_chain = chain.joints_.empty() ? "" : chain.joints_.back().name;
    std::function<void(const urdf::LinkConstSharedPtr&, const Pose&)> lump =
        [&](const urdf::LinkConstSharedPtr& l, const Pose& frame) {
          if (l->inertial && l->inertial->mass > 0) {
            if (l == link) {
              const urdf::Inertial& in = *l->inertial;
              const Eigen::Matrix3d r = from_urdf(in.origin).linear();
              Eigen::Matrix3d i;
              i << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
              cj.inertia = r * i * r.transpose();
            }
            const Eigen::Vector3d c = frame * from_urdf(l->inertial->origin).translation();
            cj.com = (cj.com * cj.mass + c * l->inertial->mass) / (cj.mass + l->inertial->mass);
            cj.mass += l->inertial->mass;
          }
          for (const urdf::JointSharedPtr& child : l->child_joints) {
            if (child->name == next_on_chain) continue;
            lump(model.getLink(child->child_link_name),
                 frame * from_urdf(child->parent_to_joint_origin_transform));
          }
        };
    lump(link, Pose::Identity());
    chain.joints_.push_back(cj);
    link = model.getLink(j->parent_link_name);
  }
  std::reverse(chain.joints_.begin(), chain.joints_.end());
  chain.dof_ = static_cast<std::size_t>(std::count_if(
      chain.joints_.begin(), chain.joints_.end(), [](const ChainJoint& j) { return j.movable; }));
  if (chain.dof_ > static_cast<std::size_t>(kMaxChainDof)) {
    throw ModelError(source + ": " + std::to_string(chain.dof_) + " movable joints from '" + base +
                     "' to '" + tip + "' (at most " + std::to_string(kMaxChainDof) + ")");
  }
  return chain;
}

std::vector<std::string> Chain::movable_names() const {
  std::vector<std::string> out;
  for (const ChainJoint& j : joints_) {
    if (j.movable) out.push_back(j.name);
  }
  return out;
}

std::vector<Pose> Chain::frames(std::span<const double> q) const {
  std::vector<Pose> out;
  out.reserve(joints_.size());
  Pose t = Pose::Identity();
  std::size_t i = 0;
  for (const ChainJoint& j : joints_) {
    t = t * j.origin * joint_motion(j, j.movable ? q[i++] : 0.0);
    out.push_back(t);
  }
  return out;
}

Pose Chain::forward(std::span<const double> q) const {
  Pose t = Pose::Identity();
  std::size_t i = 0;
  for (const ChainJoint& j : joints_) t = t * j.origin * joint_motion(j, j.movable ? q[i++] : 0.0);
  return t;
}

Eigen::Matrix<double, 6, Eigen::Dynamic> Chain::jacobian(std::span<const double> q) const {
  Eigen::Matrix<double, 6, Eigen::Dynamic> jac(6, static_cast<Eigen::Index>(dof_));
  const std::vector<Pose> f = frames(q);
  const Eigen::Vector3d tip = f.back().translation();
  Eigen::Index col = 0;
  for (std::size_t k = 0; k < joints_.size(); ++k) {
    if (!joints_[k].movable) continue;
    const Eigen::Vector3d axis = f[k].linear() * joints_[k].axis;
    const Eigen::Vector3d at = f[k].translation();
    jac.block<3, 1>(0, col) = axis.cross(tip - at);
    jac.block<3, 1>(3, col) = axis;
    ++col;
  }
  return jac;
}

ChainVector Chain::joint_torques(std::span<const double> q, std::span<const double> qdd) const {
  using Columns = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxChainDof>;
  const Eigen::Vector3d g(0, 0, -9.81);
  const auto n = static_cast<Eigen::Index>(dof_);
  ChainVector acc = ChainVector::Zero(n);
  for (std::size_t i = 0; i < qdd.size() && i < dof_; ++i)
    acc[static_cast<Eigen::Index>(i)] = qdd[i];
  // One pass down the chain: the frame after each joint, and the axes and anchors of the movable
  // joints so far — the ones that move this body.
  Columns axes(3, n), anchors(3, n), jv(3, n), jw(3, n);
  ChainVector tau = ChainVector::Zero(n);
  Pose frame = Pose::Identity();
  Eigen::Index moved = 0;
  for (const ChainJoint& body : joints_) {
    frame = frame * body.origin *
            joint_motion(body, body.movable ? q[static_cast<std::size_t>(moved)] : 0.0);
    if (body.movable) {
      axes.col(moved) = frame.linear() * body.axis;
      anchors.col(moved) = frame.translation();
      ++moved;
    }
    if (body.mass <= 0) continue;
    const Eigen::Vector3d c = frame * body.com;
    // Jacobians of this body's centre of mass and orientation.
    jv.setZero();
    jw.setZero();
    for (Eigen::Index i = 0; i < moved; ++i) {
      jv.col(i) = axes.col(i).cross(c - anchors.col(i));
      jw.col(i) = axes.col(i);
    }
    const Eigen::Matrix3d inertia = frame.linear() * body.inertia * frame.linear().transpose();
    tau.noalias() += jv.transpose() * (body.mass * (jv * acc - g));
    tau.noalias() += jw.transpose() * (inertia * (jw * acc));
  }
  return tau;
}

std::vector<double> Chain::clamp(std::span<const double> q) const {
  std::vector<double> out(q.begin(), q.end());
  std::size_t i = 0;
  for (const ChainJoint& j : joints_) {
    if (!j.movable) continue;
    out[i] = j.continuous ? std::remainder(out[i], 2 * M_PI) : std::clamp(out[i], j.lower, j.upper);
    ++i;
  }
  return out;
}

IkResult Chain::solve_from(const Pose& target, std::vector<double> q,
                           const IkOptions& options) const {
  IkResult r;
  const double w = options.orientation ? options.orientation_weight : 0.0;
  double lambda = 1e-2;
  auto error = [&](std::span<const double> x) {
    const Pose p = forward(x);
    Eigen::Matrix<double, 6, 1> e;
    e.head<3>() = target.translation() - p.translation();
    e.tail<3>() = w * rotation_error(p.linear(), target.linear());
    return e;
  };
  Eigen::Matrix<double, 6, 1> e = error(q);
  for (r.iterations = 0; r.iterations < options.max_iterations; ++r.iterations) {
    const double pos = e.head<3>().norm();
    const double rot = w > 0 ? e.tail<3>().norm() / w : 0.0;
    if (pos < options.position_tolerance && rot < options.orientation_tolerance) break;
    Eigen::Matrix<double, 6, Eigen::Dynamic> jac = jacobian(q);
    jac.bottomRows<3>() *= w;
    const Eigen::MatrixXd jjt = jac * jac.transpose();
    const Eigen::VectorXd dq =
        jac.transpose() * (jjt + lambda * lambda * Eigen::MatrixXd::Identity(6, 6)).ldlt().solve(e);
    std::vector<double> next(q);
    for (std::size_t i = 0; i < next.size(); ++i) next[i] += dq[static_cast<Eigen::Index>(i)];
    next = clamp(next);
    const Eigen::Matrix<double, 6, 1> e_next = error(next);
    if (e_next.norm() < e.norm()) {
      q = std::move(next);
      e = e_next;
      lambda = std::max(lambda * 0.5, 1e-4);
    } else {
      lambda = std::min(lambda * 4.0, 10.0);
    }
  }
  r.q = std::move(q);
  r.position_error = e.head<3>().norm();
  r.orientation_error = w > 0 ? e.tail<3>().norm() / w : 0.0;
  r.converged = r.position_error < options.position_tolerance &&
                (!options.orientation || r.orientation_error < options.orientation_tolerance);
  return r;
}

IkResult Chain::inverse(const Pose& target, std::span<const double> seed,
                        const IkOptions& options) const {
  IkResult best = solve_from(target, clamp(seed), options);
  if (best.converged) return best;
  // Deterministic restarts: the seed with each joint moved to fixed fractions of its range.
  constexpr double kFractions[] = {0.5, 0.25, 0.75, 0.1, 0.9};
  for (double f : kFractions) {
    std::vector<double> q;
    for (const ChainJoint& j : joints_) {
      if (j.movable) q.push_back(j.lower + f * (j.upper - j.lower));
    }
    IkResult r = solve_from(target, std::move(q), options);
    const auto score = [&](const IkResult& x) {
      return x.position_error + options.orientation_weight * x.orientation_error;
    };
    if (r.converged || score(r) < score(best)) best = std::move(r);
    if (best.converged) break;
  }
  return best;
}

}  // namespace osm::hal
