// The faces the camera sees — see scene_faces.hpp.
#include "sim/scene_faces.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "sim/palette.hpp"

namespace osm::sim {
namespace {

const Eigen::Vector3d kLight = Eigen::Vector3d(0.3, 0.2, 1.0).normalized();
const Eigen::Vector3d kTable(150, 115, 80);  // the table's own brown
const Eigen::Vector3d kFloor = kFloorColor;
const Eigen::Vector3d kRobot(60, 62, 70);  // dark paint: no object colour is near it
const Eigen::Vector3d kEquipment(90, 95, 100);

// Diffuse light from the room (ambient) and from a lamp above.
double shade(const Eigen::Vector3d& normal) {
  return 0.7 + 0.3 * std::max(0.0, normal.dot(kLight));
}

// The faces of what the camera sees, as they are made: each polygon in world coordinates, put
// into the camera's frame and projected, unless it faces away or is behind the lens.
class FaceMaker {
 public:
  FaceMaker(const Eigen::Isometry3d& camera, const hal::Intrinsics& k)
      : optical_(hal::optical_from_link()),
        world_to_cam_(camera.inverse()),
        k_(k),
        eye_(camera.translation()) {}

  Eigen::Vector3d to_cam(const Eigen::Vector3d& p) const { return optical_ * (world_to_cam_ * p); }
  cv::Point project(const Eigen::Vector3d& c) const {
    const Eigen::Vector2d p = hal::pixel_of(k_, c);
    return cv::Point(static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y())));
  }
  const Eigen::Vector3d& eye() const { return eye_; }
  std::vector<Face>& faces() { return faces_; }

  void polygon(const std::vector<Eigen::Vector3d>& world, const Eigen::Vector3d& normal,
               const Eigen::Vector3d& rgb, std::uint8_t label, Layer layer = kThingLayer) {
    if (normal.dot(world[0] - eye_) >= 0) return;  // facing away
    Face f{{}, 0, rgb * shade(normal), layer, label};
    for (const Eigen::Vector3d& p : world) {
      const Eigen::Vector3d c = to_cam(p);
      if (c.z() < 0.02) return;  // behind or at the lens: not drawn
      f.points.push_back(project(c));
      f.depth += c.z() / static_cast<double>(world.size());
    }
    faces_.push_back(std::move(f));
  }

  void box(const Eigen::Isometry3d& pose, const Eigen::Vector3d& size, const Eigen::Vector3d& rgb,
           std::uint8_t label, Layer layer = kThingLayer) {
    const Eigen::Vector3d h = size / 2;
    for (int axis = 0; axis < 3; ++axis) {
      for (int sign : {-1, 1}) {
        Eigen::Vector3d n = Eigen::Vector3d::Zero();
        n[axis] = sign;
        const int u = (axis + 1) % 3, v = (axis + 2) % 3;
        std::vector<Eigen::Vector3d> corners;
        for (const auto& [a, b] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
          Eigen::Vector3d c = Eigen::Vector3d::Zero();
          c[axis] = sign * h[axis];
          c[u] = a * h[u];
          c[v] = b * h[v];
          corners.push_back(pose * c);
        }
        polygon(corners, pose.linear() * n, rgb, label, layer);
      }
    }
  }

  // A disc of `radius` (m) about `centre`, as seen: one lit face.
  void disc(const Eigen::Vector3d& centre, double radius, const Eigen::Vector3d& rgb,
            std::uint8_t label) {
    const Eigen::Vector3d c = to_cam(centre);
    if (c.z() < 0.05) return;
    const double r = k_.fx * radius / c.z();
    Face f{{}, c.z(), rgb * shade(kLight), kThingLayer, label};
    for (int i = 0; i < 24; ++i) {
      const double a = 2 * M_PI * i / 24;
      f.points.push_back(project(c) + cv::Point(static_cast<int>(std::lround(r * std::cos(a))),
                                                static_cast<int>(std::lround(r * std::sin(a)))));
    }
    faces_.push_back(std::move(f));
  }

  // An object's shadow on the table top, under everything else (none when it is high above).
  void shadow(const Scene::ObjectState& o) {
    const Eigen::Vector3d p = o.pose.translation();
    const double r =
        o.spec.shape == Shape::Box ? o.spec.size.head<2>().norm() / 2 : o.spec.size.x();
    const double height = std::max(0.0, p.z());
    if (height > 0.5) return;
    Face s{{}, 0, kTable * 0.6, kShadowLayer, pixel_label("table")};
    for (int i = 0; i < 12; ++i) {
      const double a = 2 * M_PI * i / 12;
      const Eigen::Vector3d c = to_cam(Eigen::Vector3d(
          p.x() + 0.01 + r * 1.1 * std::cos(a), p.y() + 0.01 + r * 1.1 * std::sin(a), 0.001));
      if (c.z() < 0.02) break;
      s.points.push_back(project(c));
      s.depth += c.z() / 12;
    }
    if (s.points.size() == 12) faces_.push_back(std::move(s));
  }

  void object(const Scene::ObjectState& o) {
    const Eigen::Vector3d rgb = color_rgb(o.spec.color);
    const std::uint8_t label = pixel_label(o.spec.color);
    switch (o.spec.shape) {
      case Shape::Box: box(o.pose, o.spec.size, rgb, label); break;
      case Shape::Sphere: disc(o.pose.translation(), o.spec.size.x(), rgb, label); break;
      case Shape::Apple: {
        // Two lobes side by side (across the line of sight), dimpled where they meet.
        const Eigen::Vector3d across =
            (o.pose.translation() - eye_).cross(Eigen::Vector3d::UnitZ()).normalized();
        const double r = o.spec.size.x();
        disc(o.pose.translation() + 0.32 * r * across, 0.72 * r, rgb, label);
        disc(o.pose.translation() - 0.32 * r * across, 0.72 * r, rgb, label);
        break;
      }
      case Shape::Cylinder: cylinder(o, rgb, label); break;
    }
  }

 private:
  void cylinder(const Scene::ObjectState& o, const Eigen::Vector3d& rgb, std::uint8_t label) {
    const double r = o.spec.size.x(), len = o.spec.size.z();
    constexpr int kSides = 12;
    for (int i = 0; i < kSides; ++i) {
      const double a0 = 2 * M_PI * i / kSides, a1 = 2 * M_PI * (i + 1) / kSides;
      const double am = (a0 + a1) / 2;
      auto at = [&](double a, double z) {
        return o.pose * Eigen::Vector3d(r * std::cos(a), r * std::sin(a), z);
      };
      polygon({at(a0, -len / 2), at(a1, -len / 2), at(a1, len / 2), at(a0, len / 2)},
              o.pose.linear() * Eigen::Vector3d(std::cos(am), std::sin(am), 0), rgb, label);
    }
    std::vector<Eigen::Vector3d> top;
    for (int i = 0; i < kSides; ++i) {
      const double a = 2 * M_PI * i / kSides;
      top.push_back(o.pose * Eigen::Vector3d(r * std::cos(a), r * std::sin(a), len / 2));
    }
    polygon(top, o.pose.linear() * Eigen::Vector3d::UnitZ(), rgb, label);
  }

  const Eigen::Matrix3d optical_;
  const Eigen::Isometry3d world_to_cam_;
  const hal::Intrinsics& k_;
  const Eigen::Vector3d eye_;
  std::vector<Face> faces_;
};

}  // namespace

std::vector<Face> scene_faces(const Scene& scene, const Eigen::Isometry3d& camera,
                              const hal::Intrinsics& k, bool shadows) {
  FaceMaker make(camera, k);
  // The floor far below, then the table top and the equipment.
  make.polygon(
      {{-2, -3, kFloorHeight}, {4, -3, kFloorHeight}, {4, 3, kFloorHeight}, {-2, 3, kFloorHeight}},
      Eigen::Vector3d::UnitZ(), kFloor, pixel_label("floor"), kFloorLayer);
  for (const hal::Fixture& f : scene.config().fixtures) {
    if (f.name == "table") {
      make.box(f.pose, f.size, kTable, pixel_label("table"), kTableLayer);
    } else {
      make.box(f.pose, f.size, kEquipment, pixel_label("robot"));
    }
  }
  if (shadows) {
    for (const Scene::ObjectState& o : scene.objects()) make.shadow(o);
  }
  // Objects and robot links.
  for (const Scene::ObjectState& o : scene.objects()) make.object(o);
  for (const auto& [link, size, offset] : scene.link_boxes()) {
    make.box(scene.link_pose(link) * offset, size, kRobot, pixel_label("robot"));
  }
  std::vector<Face>& faces = make.faces();
  std::stable_sort(faces.begin(), faces.end(), [](const Face& a, const Face& b) {
    return a.layer != b.layer ? a.layer < b.layer : a.depth > b.depth;
  });
  return std::move(faces);
}

}  // namespace osm::sim
