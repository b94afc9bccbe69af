// thesis §4.1 — the ODE scene; see scene.hpp.
#include "sim/scene.hpp"

#include <ode/ode.h>
#include <urdf_model/model.h>

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <deque>
#include <functional>
#include <stdexcept>

#include "engine/trace/trace.hpp"

namespace osm::sim {
namespace {

constexpr double kAppleRollingDamping = 0.05;  // of the angular velocity, each ODE step
// Far faster than anything on Trisk's table moves (a scenario's push is at most 10 m/s a component,
// and a block pushed at 10 m/s into a fixture was seen to rebound at 20): an object this fast is
// the physics diverging. Falling is not counted: gravity's doing, and the floor stops it.
constexpr double kMaxObjectSpeed = 100;  // m/s, across or upwards
// The fingertips' pads give: with the contact ERP of 0.2 at a 2 ms step, a pad springs back at
// ERP / (step · CFM) ≈ 3300 N/m — a grip's 4 N sinks it about 1.2 mm. A pad that gives holds a
// disc by a strip of its rim, not by a point of its top edge: with stiff pads (CFM 1e-3,
// 100 000 N/m) the fingers met a large Token Test disc at single points, at different heights,
// and the disc turned in the grip and fell while carried (in 7 of 32 carries of four Part V
// items on seeds 1-8; none with these pads). Everything else's contacts are hard.
constexpr double kFingerPadCfm = 3e-2;
constexpr double kHardCfm = 1e-5;
// Static friction in a grasp. ODE's friction is a velocity constraint solved anew each step by an
// iterative solver, with no memory of where a contact was: a gripped token, held far inside its
// friction cone (gripped with 16 N, μ 0.8, for its 0.8 N of weight), crept down out of the
// fingers at 0.3-0.6 mm/s and was gone within a minute. So a grasp keeps an anchor — the object's
// pose in the palm's frame when two fingers came to grip it — and each finger contact's friction
// is asked to take back, at this share a step, how far the object has drifted from it along the
// contact's surface. The friction force stays bounded by μ times the normal force, so what is too
// heavy still slips: the anchor then follows it once it has slid `kAnchorSlip`.
constexpr double kAnchorErp = 0.2;
constexpr double kAnchorSlip = 0.002;  // m
// An object is placed this far above what it rests on, so that it starts touching nothing.
constexpr double kRestGap = 1e-4;

// ODE reports a bad argument or an inconsistency of its own through these handlers and then
// exits or aborts; ours throw, so the run fails with ODE's words and the engine's context.
[[noreturn]] void ode_failed(int code, const char* format, va_list args) {
  char text[512];
  std::vsnprintf(text, sizeof text, format, args);
  throw PhysicsError("the physics (ODE) failed: " + std::string(text) + " (ODE error " +
                     std::to_string(code) + ")");
}

void init_ode_once() {
  static const bool initialised = [] {
    dInitODE2(0);
    dSetErrorHandler(ode_failed);
    dSetDebugHandler(ode_failed);
    return true;
  }();
  (void)initialised;
}

void to_ode(const Eigen::Matrix3d& r, dMatrix3 m) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m[i * 4 + j] = r(i, j);
    m[i * 4 + 3] = 0;
  }
}

void set_rotation(dBodyID b, const Eigen::Matrix3d& r) {
  dMatrix3 m;
  to_ode(r, m);
  dBodySetRotation(b, m);
}

Eigen::Isometry3d body_pose(dBodyID b) {
  const dReal* p = dBodyGetPosition(b);
  const dReal* r = dBodyGetRotation(b);
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out.linear()(i, j) = r[i * 4 + j];
  }
  return out;
}

int finger_of(const std::string& link) {
  if (link == "finger_1_link") return 0;
  if (link == "finger_2_link") return 1;
  if (link == "finger_3_link") return 2;
  return -1;
}

}  // namespace

double height_of(const ObjectSpec& spec) {
  switch (spec.shape) {
    case Shape::Box:
    case Shape::Cylinder: return spec.size.z();
    case Shape::Sphere:
    case Shape::Apple: return 2 * spec.size.x();
  }
  return 0;
}

double lowest_point(const ObjectSpec& spec, const Eigen::Isometry3d& pose) {
  const Eigen::Matrix3d& r = pose.linear();
  const double z = pose.translation().z();
  switch (spec.shape) {
    case Shape::Box: {
      double reach = 0;  // how far the corners reach below the centre
      for (int i = 0; i < 3; ++i) reach += std::abs(r(2, i)) * spec.size[i] / 2;
      return z - reach;
    }
    case Shape::Cylinder: {  // ODE's cylinder stands along its own z
      const double up = std::abs(r(2, 2));
      return z - up * spec.size.z() / 2 - spec.size.x() * std::sqrt(std::max(0.0, 1 - up * up));
    }
    case Shape::Sphere:
    case Shape::Apple: return z - spec.size.x();
  }
  return z;
}

ObjectSpec resting_on(ObjectSpec top, const ObjectSpec& base, const Eigen::Vector2d& base_at,
                      double base_bottom) {
  top.at = base_at;
  top.bottom = base_bottom + kRestGap + height_of(base);
  return top;
}

struct Scene::Impl {
  struct Tag {
    enum Kind { Robot, Fixture, Object } kind;
    int index;  // link or object slot
  };
  struct Link {
    std::string name;
    dBodyID body = nullptr;  // null for the torso and for massless frames
    Eigen::Isometry3d com_from_link = Eigen::Isometry3d::Identity();
    Eigen::Isometry3d fixed = Eigen::Isometry3d::Identity();  // massless: from `parent`
    int parent = -1;  // massless frames hang off their parent link
    bool hand = false;
    int finger = -1;
  };
  struct Hinge {
    Actuator act;
    dJointID joint = nullptr;
    dJointFeedback feedback{};
    int child = -1;
    Eigen::Vector3d axis_in_child = Eigen::Vector3d::UnitZ();
    std::string mimic;        // the joint whose target it copies
    bool continuous = false;  // its error is taken the short way round
  };
  struct Object {
    ObjectSpec spec;
    dBodyID body = nullptr;
    dGeomID geom = nullptr;
    int tag = -1;
  };
  struct Touch {
    dJointID joint;
    int feedback;
    int finger;
    bool finger_is_first;
    Eigen::Vector3d point;
    int object;  // object slot, or -1
  };

  dWorldID world = nullptr;
  dSpaceID space = nullptr;
  dJointGroupID contact_group = nullptr;
  std::vector<Link> links;
  std::map<std::string, int> link_index;
  std::vector<Hinge> hinges;
  std::map<std::string, int> hinge_index;
  std::vector<Object> objects;  // slots; a removed object leaves an empty slot
  std::deque<Tag> tags;         // geom user data, stable addresses
  std::vector<dGeomID> robot_geoms;
  std::vector<dJointFeedback> contact_feedback;
  std::vector<Touch> touches;
  std::vector<int> hand_touched;                   // object slots touched by the hand this step
  std::vector<std::pair<int, int>> robot_touched;  // (link, object slot) this step
  SceneConfig config;
  int palm = -1;  // the palm's link
  struct Anchor {
    int object = -1;  // the object slot gripped, or -1
    Eigen::Isometry3d in_palm = Eigen::Isometry3d::Identity();
  } anchor;

  Eigen::Isometry3d palm_pose() const {
    return body_pose(links[static_cast<std::size_t>(palm)].body);
  }
  // How far the point `p` of the anchored object is from where the grasp's anchor holds it.
  Eigen::Vector3d drift(const Eigen::Vector3d& p) const {
    const Eigen::Isometry3d now = body_pose(objects[static_cast<std::size_t>(anchor.object)].body);
    return p - palm_pose() * anchor.in_palm * now.inverse() * p;
  }
  // A finger's contact `c` with the anchored object asks its friction to take the drift back
  // (`object_first`: the object is the contact's first body).
  void pull_to_anchor(dContact& c, bool object_first) const {
    const Eigen::Vector3d n(c.geom.normal[0], c.geom.normal[1], c.geom.normal[2]);
    Eigen::Vector3d d = drift({c.geom.pos[0], c.geom.pos[1], c.geom.pos[2]});
    d -= d.dot(n) * n;
    if (d.norm() < 1e-9) return;
    const Eigen::Vector3d along = d.normalized();
    c.surface.mode |= dContactFDir1 | dContactMotion1;
    for (int k = 0; k < 3; ++k) c.fdir1[k] = along[k];
    // The contact's first body moving against the second along `along` at this speed.
    c.surface.motion1 = (object_first ? -1 : 1) * kAnchorErp * d.norm() / config.step_s;
  }
  // After a step: the object two or more fingers grip is anchored where it is now, and stays so
  // until it has slid `kAnchorSlip` from there or is let go.
  void update_anchor() {
    int gripped = -1;  // an object two fingers touch (no allocation: a step's touches are few)
    for (const Touch& t : touches) {
      if (t.object < 0) continue;
      for (const Touch& u : touches) {
        if (u.object == t.object && u.finger != t.finger) gripped = t.object;
      }
    }
    if (gripped < 0) {
      anchor.object = -1;
      return;
    }
    const Eigen::Isometry3d now = body_pose(objects[static_cast<std::size_t>(gripped)].body);
    const Eigen::Isometry3d in_palm = palm_pose().inverse() * now;
    if (anchor.object == gripped) {
      const Eigen::Isometry3d moved = anchor.in_palm.inverse() * in_palm;
      const double reach = objects[static_cast<std::size_t>(gripped)].spec.size.maxCoeff();
      const double slid =
          moved.translation().norm() + Eigen::AngleAxisd(moved.linear()).angle() * reach;
      if (slid < kAnchorSlip) return;
    }
    anchor = {gripped, in_palm};
  }

  double friction(const Tag& t) const {
    switch (t.kind) {
      case Tag::Robot: return config.finger_friction;
      case Tag::Fixture: return config.table_friction;
      case Tag::Object: return objects[static_cast<std::size_t>(t.index)].spec.friction;
    }
    return 0.5;
  }

  void collide(dGeomID a, dGeomID b) {
    const Tag& ta = *static_cast<const Tag*>(dGeomGetData(a));
    const Tag& tb = *static_cast<const Tag*>(dGeomGetData(b));
    if (ta.kind == Tag::Robot && tb.kind == Tag::Robot) return;  // no self-collision in physics
    dBodyID ba = dGeomGetBody(a), bb = dGeomGetBody(b);
    // Nothing between two static geoms, or two at rest (asleep), or one asleep on a static one.
    if ((!ba || !dBodyIsEnabled(ba)) && (!bb || !dBodyIsEnabled(bb))) return;
    dContact c[8];
    const int n = dCollide(a, b, 8, &c[0].geom, sizeof(dContact));
    for (int i = 0; i < n; ++i) {
      c[i].surface.mode = dContactApprox1 | dContactSoftCFM | dContactSoftERP;
      c[i].surface.mu = std::min(friction(ta), friction(tb));
      // Fingertips are padded (kFingerPadCfm); everything else is hard.
      const bool finger =
          (ta.kind == Tag::Robot && links[static_cast<std::size_t>(ta.index)].finger >= 0) ||
          (tb.kind == Tag::Robot && links[static_cast<std::size_t>(tb.index)].finger >= 0);
      c[i].surface.soft_cfm = finger ? kFingerPadCfm : kHardCfm;
      c[i].surface.soft_erp = 0.2;
      const Tag* held = ta.kind == Tag::Object ? &ta : (tb.kind == Tag::Object ? &tb : nullptr);
      if (finger && held && held->index == anchor.object) pull_to_anchor(c[i], held == &ta);
      dJointID j = dJointCreateContact(world, contact_group, &c[i]);
      dJointAttach(j, ba, bb);
      const Tag* robot = ta.kind == Tag::Robot ? &ta : (tb.kind == Tag::Robot ? &tb : nullptr);
      const Tag* object = ta.kind == Tag::Object ? &ta : (tb.kind == Tag::Object ? &tb : nullptr);
      if (robot == nullptr) continue;
      const Link& link = links[static_cast<std::size_t>(robot->index)];
      if (object && link.hand) hand_touched.push_back(object->index);
      if (object) robot_touched.emplace_back(robot->index, object->index);
      if (link.finger >= 0 && contact_feedback.size() < contact_feedback.capacity()) {
        contact_feedback.push_back({});
        touches.push_back({j, static_cast<int>(contact_feedback.size()) - 1, link.finger,
                           robot == &ta,
                           Eigen::Vector3d(c[i].geom.pos[0], c[i].geom.pos[1], c[i].geom.pos[2]),
                           object ? object->index : -1});
      }
    }
  }

  static void near(void* data, dGeomID a, dGeomID b) { static_cast<Impl*>(data)->collide(a, b); }

  Eigen::Isometry3d link_pose(int i) const {
    const Link& l = links[static_cast<std::size_t>(i)];
    if (l.body) return body_pose(l.body) * l.com_from_link.inverse();
    if (l.parent >= 0) return link_pose(l.parent) * l.fixed;
    return l.fixed;  // the torso: fixed in the world
  }

  // Building the scene: the world and its space, the floor and the fixtures, the robot link by
  // link from `link` (its frame `frame`, its parent link `parent`, -1 for the root) with its
  // collision boxes and the hinges to its children.
  void create_world(const SceneConfig& c);
  void add_fixtures(const SceneConfig& c);
  void add_link(const urdf::ModelInterface& m, const urdf::LinkConstSharedPtr& link,
                const Eigen::Isometry3d& frame, int parent, std::vector<LinkBox>& boxes,
                std::vector<std::string>& joints);
  Link make_link(const urdf::LinkConstSharedPtr& link, const Eigen::Isometry3d& frame, int parent);
  void add_collision_boxes(const urdf::LinkConstSharedPtr& link, int index,
                           const Eigen::Isometry3d& frame, std::vector<LinkBox>& boxes);
  void add_hinge(const urdf::Joint& j, int child, int parent, const Eigen::Isometry3d& child_frame,
                 std::vector<std::string>& joints);
};

void Scene::Impl::create_world(const SceneConfig& c) {
  world = dWorldCreate();
  dWorldSetGravity(world, 0, 0, -9.81);
  dWorldSetQuickStepNumIterations(world, c.solver_iterations);
  dWorldSetERP(world, 0.2);
  dWorldSetCFM(world, 1e-6);
  // A hash space: near pairs from a grid of cells rather than every pair of geoms (the cost of a
  // step grew with every object on the table); like the simple space, it reports pairs in a
  // fixed order.
  space = dHashSpaceCreate(nullptr);
  // Resting objects sleep (auto-disable): they leave the solver until something touches them.
  // The robot's links never do: their motors must act at once.
  dWorldSetAutoDisableFlag(world, 1);
  dWorldSetAutoDisableLinearThreshold(world, 0.005);
  dWorldSetAutoDisableAngularThreshold(world, 0.02);
  dWorldSetAutoDisableSteps(world, 25);
  contact_group = dJointGroupCreate(0);
  contact_feedback.reserve(256);
}

// The floor, and the fixtures on it (the table's top is z = 0), static.
void Scene::Impl::add_fixtures(const SceneConfig& c) {
  tags.push_back({Tag::Fixture, 0});
  dGeomSetData(dCreatePlane(space, 0, 0, 1, kFloorHeight), &tags.back());
  for (const hal::Fixture& f : c.fixtures) {
    tags.push_back({Tag::Fixture, 0});
    dGeomID g = dCreateBox(space, f.size.x(), f.size.y(), f.size.z());
    dGeomSetPosition(g, f.pose.translation().x(), f.pose.translation().y(),
                     f.pose.translation().z());
    dMatrix3 r;
    to_ode(f.pose.linear(), r);
    dGeomSetRotation(g, r);
    dGeomSetData(g, &tags.back());
  }
}

// A link: a body with its mass at its centre of mass, or (massless) a frame fixed to its parent.
Scene::Impl::Link Scene::Impl::make_link(const urdf::LinkConstSharedPtr& link,
                                         const Eigen::Isometry3d& frame, int parent) {
  Link l;
  l.name = link->name;
  l.parent = parent;
  l.finger = finger_of(link->name);
  l.hand = l.finger >= 0 || link->name == "palm";
  const bool root = parent < 0;
  if (!root && link->inertial && link->inertial->mass > 0) {
    const urdf::Inertial& in = *link->inertial;
    l.com_from_link = hal::from_urdf(in.origin);
    const Eigen::Isometry3d com = frame * l.com_from_link;
    l.body = dBodyCreate(world);
    dBodySetPosition(l.body, com.translation().x(), com.translation().y(), com.translation().z());
    set_rotation(l.body, com.linear());
    dMass mass;
    dMassSetParameters(&mass, in.mass, 0, 0, 0, in.ixx, in.iyy, in.izz, in.ixy, in.ixz, in.iyz);
    dBodySetMass(l.body, &mass);
    dBodySetAutoDisableFlag(l.body, 0);
  } else if (root) {
    l.fixed = frame;
  } else {  // a massless frame: fixed to its parent link
    l.fixed = link->parent_joint
                  ? hal::from_urdf(link->parent_joint->parent_to_joint_origin_transform)
                  : Eigen::Isometry3d::Identity();
  }
  return l;
}

void Scene::Impl::add_collision_boxes(const urdf::LinkConstSharedPtr& link, int index,
                                      const Eigen::Isometry3d& frame, std::vector<LinkBox>& boxes) {
  const Link& l = links[static_cast<std::size_t>(index)];
  for (const urdf::CollisionSharedPtr& c : link->collision_array) {
    if (!c || !c->geometry || c->geometry->type != urdf::Geometry::BOX) continue;
    const auto& box = static_cast<const urdf::Box&>(*c->geometry);
    dGeomID g = dCreateBox(space, box.dim.x, box.dim.y, box.dim.z);
    boxes.push_back(
        {link->name, Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z), hal::from_urdf(c->origin)});
    tags.push_back({Tag::Robot, index});
    dGeomSetData(g, &tags.back());
    const Eigen::Isometry3d offset = l.com_from_link.inverse() * hal::from_urdf(c->origin);
    if (l.body) {
      dGeomSetBody(g, l.body);
      dGeomSetOffsetPosition(g, offset.translation().x(), offset.translation().y(),
                             offset.translation().z());
    } else {
      const Eigen::Isometry3d world_pose = frame * hal::from_urdf(c->origin);
      dGeomSetPosition(g, world_pose.translation().x(), world_pose.translation().y(),
                       world_pose.translation().z());
    }
    robot_geoms.push_back(g);
  }
}

void Scene::Impl::add_hinge(const urdf::Joint& j, int child, int parent,
                            const Eigen::Isometry3d& child_frame,
                            std::vector<std::string>& joints) {
  Link& cl = links[static_cast<std::size_t>(child)];
  Hinge h;
  h.child = child;
  h.act.name = j.name;
  h.act.max_velocity = j.limits ? j.limits->velocity : 1.0;
  h.act.max_effort = j.limits ? j.limits->effort : 1.0;
  h.axis_in_child = Eigen::Vector3d(j.axis.x, j.axis.y, j.axis.z).normalized();
  if (j.mimic) h.mimic = j.mimic->joint_name;
  h.continuous = j.type == urdf::Joint::CONTINUOUS;
  h.joint = dJointCreateHinge(world, nullptr);
  dJointAttach(h.joint, cl.body, links[static_cast<std::size_t>(parent)].body);
  const Eigen::Vector3d at = child_frame.translation();
  const Eigen::Vector3d axis = child_frame.linear() * h.axis_in_child;
  dJointSetHingeAnchor(h.joint, at.x(), at.y(), at.z());
  dJointSetHingeAxis(h.joint, axis.x(), axis.y(), axis.z());
  if (j.type == urdf::Joint::REVOLUTE && j.limits) {
    dJointSetHingeParam(h.joint, dParamLoStop, j.limits->lower);
    dJointSetHingeParam(h.joint, dParamHiStop, j.limits->upper);
  }
  const int hi = static_cast<int>(hinges.size());
  hinges.push_back(h);
  hinge_index[j.name] = hi;
  joints.push_back(j.name);
}

void Scene::Impl::add_link(const urdf::ModelInterface& m, const urdf::LinkConstSharedPtr& link,
                           const Eigen::Isometry3d& frame, int parent, std::vector<LinkBox>& boxes,
                           std::vector<std::string>& joints) {
  const int index = static_cast<int>(links.size());
  links.push_back(make_link(link, frame, parent));
  link_index[link->name] = index;
  add_collision_boxes(link, index, frame, boxes);
  for (const urdf::JointSharedPtr& j : link->child_joints) {
    const urdf::LinkConstSharedPtr child = m.getLink(j->child_link_name);
    const Eigen::Isometry3d child_frame =
        frame * hal::from_urdf(j->parent_to_joint_origin_transform);
    add_link(m, child, child_frame, index, boxes, joints);
    const int ci = link_index[child->name];
    if (j->type == urdf::Joint::FIXED || !links[static_cast<std::size_t>(ci)].body) continue;
    add_hinge(*j, ci, index, child_frame, joints);
  }
}

Scene::Scene(const hal::RobotModel& model, SceneConfig config)
    : impl_(std::make_unique<Impl>()), config_(config) {
  init_ode_once();
  dRandSetSeed(config.seed);
  Impl& s = *impl_;
  s.config = config;
  s.create_world(config);
  s.add_fixtures(config);
  // The robot, link by link from the root, at zero joint angles.
  s.add_link(model.urdf(), model.urdf().getRoot(), Eigen::Isometry3d::Identity(), -1, link_boxes_,
             joint_names_);
  s.palm = s.link_index.at("palm");
  for (Impl::Hinge& h : s.hinges) dJointSetFeedback(h.joint, &h.feedback);
}

Scene::~Scene() {
  dJointGroupDestroy(impl_->contact_group);
  dSpaceDestroy(impl_->space);  // destroys its geoms
  dWorldDestroy(impl_->world);  // destroys bodies and joints
}

void Scene::add_object(const ObjectSpec& spec) {
  Impl& s = *impl_;
  for (const Impl::Object& o : s.objects) {
    if (o.body && o.spec.id == spec.id) {
      throw LogicError("scene: object '" + spec.id + "' already exists");
    }
  }
  Impl::Object o;
  o.spec = spec;
  o.body = dBodyCreate(s.world);
  dMass mass;
  double half_height = 0;
  switch (spec.shape) {
    case Shape::Box:
      o.geom = dCreateBox(s.space, spec.size.x(), spec.size.y(), spec.size.z());
      dMassSetBoxTotal(&mass, spec.mass, spec.size.x(), spec.size.y(), spec.size.z());
      half_height = spec.size.z() / 2;
      break;
    case Shape::Sphere:
    case Shape::Apple:
      o.geom = dCreateSphere(s.space, spec.size.x());
      dMassSetSphereTotal(&mass, spec.mass, spec.size.x());
      half_height = spec.size.x();
      break;
    case Shape::Cylinder:
      o.geom = dCreateCylinder(s.space, spec.size.x(), spec.size.z());
      dMassSetCylinderTotal(&mass, spec.mass, 3, spec.size.x(), spec.size.z());
      half_height = spec.size.z() / 2;
      break;
  }
  dBodySetMass(o.body, &mass);
  // An apple is no ball: its uneven, flattened bottom stops it rolling away when nudged (a
  // sphere collider with rolling resistance).
  if (spec.shape == Shape::Apple) dBodySetAngularDamping(o.body, kAppleRollingDamping);
  dGeomSetBody(o.geom, o.body);
  const int slot = static_cast<int>(s.objects.size());
  s.tags.push_back({Impl::Tag::Object, slot});
  o.tag = static_cast<int>(s.tags.size()) - 1;
  dGeomSetData(o.geom, &s.tags.back());
  s.objects.push_back(o);
  set_object_pose(spec.id,
                  Eigen::Vector3d(spec.at.x(), spec.at.y(), spec.bottom + half_height + kRestGap),
                  spec.yaw);
}

std::optional<Scene::Overlap> Scene::overlap(double depth, const std::string& with) const {
  const Impl& s = *impl_;
  std::array<dContactGeom, 8> contacts{};
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    for (std::size_t j = i + 1; j < s.objects.size(); ++j) {
      const Impl::Object &a = s.objects[i], &b = s.objects[j];
      if (a.geom == nullptr || b.geom == nullptr) continue;
      if (!with.empty() && a.spec.id != with && b.spec.id != with) continue;
      const int n = dCollide(a.geom, b.geom, static_cast<int>(contacts.size()), contacts.data(),
                             sizeof(dContactGeom));
      double deepest = 0;
      for (int k = 0; k < n; ++k) {
        deepest =
            std::max(deepest, static_cast<double>(contacts[static_cast<std::size_t>(k)].depth));
      }
      if (deepest > depth) return Overlap{a.spec.id, b.spec.id, deepest};
    }
  }
  return std::nullopt;
}

void Scene::remove_object(const std::string& id) {
  for (Impl::Object& o : impl_->objects) {
    if (o.body && o.spec.id == id) {
      if (impl_->anchor.object == static_cast<int>(&o - impl_->objects.data()))
        impl_->anchor.object = -1;
      dGeomDestroy(o.geom);
      dBodyDestroy(o.body);
      o.body = nullptr;
      o.geom = nullptr;
      // What rested on it wakes, and falls.
      for (Impl::Object& other : impl_->objects) {
        if (other.body) dBodyEnable(other.body);
      }
      return;
    }
  }
  throw LogicError("scene: no object '" + id + "'");
}

void Scene::set_object_pose(const std::string& id, const Eigen::Vector3d& at, double yaw) {
  for (Impl::Object& o : impl_->objects) {
    if (o.body && o.spec.id == id) {
      dBodySetPosition(o.body, at.x(), at.y(), at.z());
      set_rotation(o.body, Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix());
      dBodySetLinearVel(o.body, 0, 0, 0);
      dBodySetAngularVel(o.body, 0, 0, 0);
      dBodyEnable(o.body);
      return;
    }
  }
  throw LogicError("scene: no object '" + id + "'");
}

void Scene::set_object_velocity(const std::string& id, const Eigen::Vector3d& v) {
  for (Impl::Object& o : impl_->objects) {
    if (o.body && o.spec.id == id) {
      dBodySetLinearVel(o.body, v.x(), v.y(), v.z());
      dBodyEnable(o.body);
      return;
    }
  }
  throw LogicError("scene: no object '" + id + "'");
}

Actuator& Scene::actuator(const std::string& joint) {
  auto it = impl_->hinge_index.find(joint);
  if (it == impl_->hinge_index.end()) throw LogicError("scene: no joint '" + joint + "'");
  return impl_->hinges[static_cast<std::size_t>(it->second)].act;
}

double Scene::angle(const std::string& joint) const {
  return dJointGetHingeAngle(
      impl_->hinges.at(static_cast<std::size_t>(impl_->hinge_index.at(joint))).joint);
}

double Scene::rate(const std::string& joint) const {
  return dJointGetHingeAngleRate(
      impl_->hinges.at(static_cast<std::size_t>(impl_->hinge_index.at(joint))).joint);
}

double Scene::torque(const std::string& joint) const {
  const Impl::Hinge& h = impl_->hinges.at(static_cast<std::size_t>(impl_->hinge_index.at(joint)));
  // ODE reports the joint's force and torque on the child about the child's centre of mass; the
  // load on the joint is the torque about its anchor.
  const Eigen::Vector3d f(h.feedback.f1[0], h.feedback.f1[1], h.feedback.f1[2]);
  const Eigen::Vector3d t(h.feedback.t1[0], h.feedback.t1[1], h.feedback.t1[2]);
  dVector3 anchor;
  dJointGetHingeAnchor(h.joint, anchor);
  const Eigen::Isometry3d child = body_pose(impl_->links[static_cast<std::size_t>(h.child)].body);
  const Eigen::Vector3d arm =
      child.translation() - Eigen::Vector3d(anchor[0], anchor[1], anchor[2]);
  const Eigen::Vector3d axis = child.linear() * h.axis_in_child;
  return (t + arm.cross(f)).dot(axis);
}

Eigen::Isometry3d Scene::link_pose(const std::string& link) const {
  auto it = impl_->link_index.find(link);
  if (it == impl_->link_index.end()) throw LogicError("scene: no link '" + link + "'");
  return impl_->link_pose(it->second);
}

void Scene::step() {
  Impl& s = *impl_;
  for (Impl::Hinge& h : s.hinges) {
    if (!h.mimic.empty())
      h.act.target = s.hinges[static_cast<std::size_t>(s.hinge_index[h.mimic])].act.target;
    double error = h.act.target - dJointGetHingeAngle(h.joint);
    if (h.continuous) error = std::remainder(error, 2 * M_PI);
    const double v = std::clamp(h.act.gain * error, -h.act.max_velocity, h.act.max_velocity);
    dJointSetHingeParam(h.joint, dParamVel, v);
    dJointSetHingeParam(h.joint, dParamFMax, h.act.max_effort);
  }
  s.contact_feedback.clear();
  s.touches.clear();
  s.hand_touched.clear();
  s.robot_touched.clear();
  dSpaceCollide(s.space, &s, &Impl::near);
  for (const Impl::Touch& t : s.touches) {
    dJointSetFeedback(t.joint, &s.contact_feedback[static_cast<std::size_t>(t.feedback)]);
  }
  dWorldQuickStep(s.world, config_.step_s);
  ++steps_;
  for (const Impl::Object& o : s.objects) {
    if (o.body == nullptr) continue;
    // Across and up: an object knocked off the table falls with nothing below it, as fast as
    // gravity makes it.
    const dReal* v = dBodyGetLinearVel(o.body);
    if (std::hypot(v[0], v[1]) <= kMaxObjectSpeed && v[2] <= kMaxObjectSpeed) continue;  // NaN: not
    const double speed = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    char text[160];
    std::snprintf(text, sizeof text,
                  "' moved at %.1f m/s at %.3f s (nothing on the table moves "
                  "faster than %.0f m/s)",
                  speed, time(), kMaxObjectSpeed);
    throw PhysicsError("the physics diverged: object '" + o.spec.id + text);
  }

  for (FingerContact& f : fingers_) f = FingerContact{};
  std::array<double, 3> weight{};
  for (const Impl::Touch& t : s.touches) {
    const dJointFeedback& fb = s.contact_feedback[static_cast<std::size_t>(t.feedback)];
    const dReal* f = t.finger_is_first ? fb.f1 : fb.f2;
    const Eigen::Vector3d force(f[0], f[1], f[2]);
    FingerContact& fc = fingers_[static_cast<std::size_t>(t.finger)];
    fc.force += force;
    fc.point += force.norm() * t.point;
    weight[static_cast<std::size_t>(t.finger)] += force.norm();
    fc.touching = true;
    if (t.object >= 0) {
      const std::string& id = s.objects[static_cast<std::size_t>(t.object)].spec.id;
      if (std::find(fc.objects.begin(), fc.objects.end(), id) == fc.objects.end())
        fc.objects.push_back(id);
    }
  }
  for (std::size_t i = 0; i < 3; ++i) {
    if (weight[i] > 0) fingers_[i].point /= weight[i];
  }
  s.update_anchor();
  hand_contacts_.clear();
  for (int slot : s.hand_touched) {
    const std::string& id = s.objects[static_cast<std::size_t>(slot)].spec.id;
    if (std::find(hand_contacts_.begin(), hand_contacts_.end(), id) == hand_contacts_.end()) {
      hand_contacts_.push_back(id);
    }
  }
  robot_contacts_.clear();
  for (const auto& [link, slot] : s.robot_touched) {
    std::pair<std::string, std::string> c{s.links[static_cast<std::size_t>(link)].name,
                                          s.objects[static_cast<std::size_t>(slot)].spec.id};
    if (std::find(robot_contacts_.begin(), robot_contacts_.end(), c) == robot_contacts_.end()) {
      robot_contacts_.push_back(std::move(c));
    }
  }
  dJointGroupEmpty(s.contact_group);
}

std::vector<Scene::ObjectState> Scene::objects() const {
  std::vector<ObjectState> out;
  for (const Impl::Object& o : impl_->objects) {
    if (!o.body) continue;
    const dReal* v = dBodyGetLinearVel(o.body);
    out.push_back({o.spec, body_pose(o.body), Eigen::Vector3d(v[0], v[1], v[2])});
  }
  return out;
}

std::optional<Scene::ObjectState> Scene::object(const std::string& id) const {
  for (const ObjectState& o : objects()) {
    if (o.spec.id == id) return o;
  }
  return std::nullopt;
}

std::uint64_t Scene::state_hash() const {
  std::uint64_t h = fnv1a64({});
  auto add = [&](const dReal* v, int n) {
    h = fnv1a64(std::string_view(reinterpret_cast<const char*>(v), sizeof(dReal) * n), h);
  };
  auto body = [&](dBodyID b) {
    add(dBodyGetPosition(b), 3);
    add(dBodyGetQuaternion(b), 4);
    add(dBodyGetLinearVel(b), 3);
    add(dBodyGetAngularVel(b), 3);
  };
  for (const Impl::Link& l : impl_->links) {
    if (l.body) body(l.body);
  }
  for (const Impl::Object& o : impl_->objects) {
    if (o.body) body(o.body);
  }
  return h;
}

}  // namespace osm::sim
