// The camera renderer — see renderer.hpp.
#include "sim/renderer.hpp"

#include "hal/camera_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace osm::sim {
namespace {

// Layers are drawn in order — the floor, the table top, shadows on it, then everything else —
// and each layer far to near.
enum Layer { kFloorLayer, kTableLayer, kShadowLayer, kThingLayer };

struct Face {
  std::vector<cv::Point> points;
  double depth = 0;       // mean distance along the optical axis
  Eigen::Vector3d color;  // shaded, 0..255
  Layer layer = kThingLayer;
  std::uint8_t label = 0;  // index into pixel_labels()
};

constexpr std::size_t kNoiseOffsets = 1 << 18;

const Eigen::Vector3d kLight = Eigen::Vector3d(0.3, 0.2, 1.0).normalized();
const Eigen::Vector3d kTable(150, 115, 80);  // the table's own brown
const Eigen::Vector3d kFloor(70, 70, 75);
const Eigen::Vector3d kRobot(60, 62, 70);  // dark paint: no object colour is near it
const Eigen::Vector3d kEquipment(90, 95, 100);

// Diffuse light from the room (ambient) and from a lamp above.
double shade(const Eigen::Vector3d& normal) {
  return 0.7 + 0.3 * std::max(0.0, normal.dot(kLight));
}

std::uint8_t label_of(const std::string& name) {
  const auto& names = pixel_labels();
  return static_cast<std::uint8_t>(std::find(names.begin(), names.end(), name) - names.begin());
}

}  // namespace

const std::vector<std::string>& pixel_labels() {
  static const std::vector<std::string> names = {"none",  "floor",  "table",  "robot", "red",
                                                 "green", "blue",   "yellow", "white", "black",
                                                 "gray",  "orange", "purple", "brown"};
  return names;
}

Eigen::Vector3d color_rgb(const std::string& name) {
  static const std::map<std::string, Eigen::Vector3d> colors = {
      {"red", {200, 30, 30}},     {"green", {40, 160, 50}},   {"blue", {35, 60, 190}},
      {"yellow", {220, 200, 40}}, {"white", {235, 235, 235}}, {"black", {25, 25, 25}},
      {"gray", {128, 128, 128}},  {"orange", {230, 120, 30}}, {"purple", {120, 50, 150}},
      {"brown", {110, 70, 40}},
  };
  auto it = colors.find(name);
  return it == colors.end() ? Eigen::Vector3d(128, 128, 128) : it->second;
}

Renderer::Renderer(RenderConfig config) : config_(config) {
  const double f = config.width / 2.0 / std::tan(config.fov_deg * M_PI / 360.0);
  intrinsics_ = {
      f,         f,        config.width / 2.0, config.height / 2.0, config.width, config.height,
      config.k1, config.k2};
  std::mt19937_64 rng(0x05a1);
  std::normal_distribution<float> unit(0, 1);
  noise_.resize(static_cast<std::size_t>(config.width * config.height * 3) + kNoiseOffsets);
  for (float& n : noise_) n = unit(rng);
}

hal::Frame Renderer::render(const Scene& scene, const Eigen::Isometry3d& camera, Tick taken,
                            std::mt19937_64& rng, double noise_scale,
                            std::vector<std::uint8_t>* labels) const {
  const Eigen::Matrix3d optical = hal::optical_from_link();
  const Eigen::Isometry3d world_to_cam = camera.inverse();
  const hal::Intrinsics& k = intrinsics_;
  auto to_cam = [&](const Eigen::Vector3d& p) -> Eigen::Vector3d {
    return optical * (world_to_cam * p);
  };
  auto project = [&](const Eigen::Vector3d& c) {
    const Eigen::Vector2d p = hal::pixel_of(k, c);
    return cv::Point(static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y())));
  };
  const Eigen::Vector3d eye = camera.translation();
  std::vector<Face> faces;
  auto add_polygon = [&](const std::vector<Eigen::Vector3d>& world, const Eigen::Vector3d& normal,
                         const Eigen::Vector3d& rgb, std::uint8_t label,
                         Layer layer = kThingLayer) {
    if (normal.dot(world[0] - eye) >= 0) return;  // facing away
    Face f{{}, 0, rgb * shade(normal), layer, label};
    for (const Eigen::Vector3d& p : world) {
      const Eigen::Vector3d c = to_cam(p);
      if (c.z() < 0.02) return;  // behind or at the lens: not drawn
      f.points.push_back(project(c));
      f.depth += c.z() / static_cast<double>(world.size());
    }
    faces.push_back(std::move(f));
  };
  auto add_box = [&](const Eigen::Isometry3d& pose, const Eigen::Vector3d& size,
                     const Eigen::Vector3d& rgb, std::uint8_t label, Layer layer = kThingLayer) {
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
        add_polygon(corners, pose.linear() * n, rgb, label, layer);
      }
    }
  };

  // The floor far below, then the table top and the equipment.
  add_polygon({{-2, -3, -0.75}, {4, -3, -0.75}, {4, 3, -0.75}, {-2, 3, -0.75}},
              Eigen::Vector3d::UnitZ(), kFloor, label_of("floor"), kFloorLayer);
  for (const hal::Fixture& f : scene.config().fixtures) {
    if (f.name == "table") {
      add_box(f.pose, f.size, kTable, label_of("table"), kTableLayer);
    } else {
      add_box(f.pose, f.size, kEquipment, label_of("robot"));
    }
  }

  // RGB, the floor's colour where nothing is drawn: one row filled, then copied (OpenCV's fill of
  // a three-channel image by a scalar took a tenth of a scenario's run at 640 x 480).
  cv::Mat img(k.height, k.width, CV_8UC3);
  for (int x = 0; x < k.width; ++x) {
    img.at<cv::Vec3b>(0, x) = cv::Vec3b(static_cast<std::uint8_t>(kFloor.x()),
                                        static_cast<std::uint8_t>(kFloor.y()),
                                        static_cast<std::uint8_t>(kFloor.z()));
  }
  for (int y = 1; y < k.height; ++y) img.row(0).copyTo(img.row(y));
  // Shadows lie on the table top, under everything else.
  for (const Scene::ObjectState& o : scene.objects()) {
    const Eigen::Vector3d p = o.pose.translation();
    const double r =
        o.spec.shape == Shape::Box ? o.spec.size.head<2>().norm() / 2 : o.spec.size.x();
    const double height = std::max(0.0, p.z());
    if (!config_.shadows || height > 0.5) continue;
    Face s{{}, 0, kTable * 0.6, kShadowLayer, label_of("table")};
    for (int i = 0; i < 12; ++i) {
      const double a = 2 * M_PI * i / 12;
      const Eigen::Vector3d c = to_cam(Eigen::Vector3d(
          p.x() + 0.01 + r * 1.1 * std::cos(a), p.y() + 0.01 + r * 1.1 * std::sin(a), 0.001));
      if (c.z() < 0.02) break;
      s.points.push_back(project(c));
      s.depth += c.z() / 12;
    }
    if (s.points.size() == 12) faces.push_back(std::move(s));
  }
  // Objects and robot links.
  for (const Scene::ObjectState& o : scene.objects()) {
    const Eigen::Vector3d rgb = color_rgb(o.spec.color);
    const std::uint8_t label = label_of(o.spec.color);
    // A disc of `radius` (m) about `centre`, as seen: one lit face.
    auto add_disc = [&](const Eigen::Vector3d& centre, double radius) {
      const Eigen::Vector3d c = to_cam(centre);
      if (c.z() < 0.05) return;
      const double r = k.fx * radius / c.z();
      Face f{{}, c.z(), rgb * shade(kLight), kThingLayer, label};
      for (int i = 0; i < 24; ++i) {
        const double a = 2 * M_PI * i / 24;
        f.points.push_back(project(c) + cv::Point(static_cast<int>(std::lround(r * std::cos(a))),
                                                  static_cast<int>(std::lround(r * std::sin(a)))));
      }
      faces.push_back(std::move(f));
    };
    switch (o.spec.shape) {
      case Shape::Box: add_box(o.pose, o.spec.size, rgb, label); break;
      case Shape::Sphere: add_disc(o.pose.translation(), o.spec.size.x()); break;
      case Shape::Apple: {
        // Two lobes side by side (across the line of sight), dimpled where they meet.
        const Eigen::Vector3d across =
            (o.pose.translation() - eye).cross(Eigen::Vector3d::UnitZ()).normalized();
        const double r = o.spec.size.x();
        add_disc(o.pose.translation() + 0.32 * r * across, 0.72 * r);
        add_disc(o.pose.translation() - 0.32 * r * across, 0.72 * r);
        break;
      }
      case Shape::Cylinder: {
        const double r = o.spec.size.x(), len = o.spec.size.z();
        constexpr int kSides = 12;
        for (int i = 0; i < kSides; ++i) {
          const double a0 = 2 * M_PI * i / kSides, a1 = 2 * M_PI * (i + 1) / kSides;
          const double am = (a0 + a1) / 2;
          auto at = [&](double a, double z) {
            return o.pose * Eigen::Vector3d(r * std::cos(a), r * std::sin(a), z);
          };
          add_polygon({at(a0, -len / 2), at(a1, -len / 2), at(a1, len / 2), at(a0, len / 2)},
                      o.pose.linear() * Eigen::Vector3d(std::cos(am), std::sin(am), 0), rgb, label);
        }
        std::vector<Eigen::Vector3d> top;
        for (int i = 0; i < kSides; ++i) {
          const double a = 2 * M_PI * i / kSides;
          top.push_back(o.pose * Eigen::Vector3d(r * std::cos(a), r * std::sin(a), len / 2));
        }
        add_polygon(top, o.pose.linear() * Eigen::Vector3d::UnitZ(), rgb, label);
        break;
      }
    }
  }
  for (const auto& [link, size, offset] : scene.link_boxes()) {
    add_box(scene.link_pose(link) * offset, size, kRobot, label_of("robot"));
  }

  std::stable_sort(faces.begin(), faces.end(), [](const Face& a, const Face& b) {
    return a.layer != b.layer ? a.layer < b.layer : a.depth > b.depth;
  });
  cv::Mat label_img;
  if (labels) label_img = cv::Mat(k.height, k.width, CV_8UC1, cv::Scalar(label_of("floor")));
  for (const Face& f : faces) {
    cv::fillConvexPoly(img, f.points, cv::Scalar(f.color.x(), f.color.y(), f.color.z()),
                       cv::LINE_8);
    if (labels) cv::fillConvexPoly(label_img, f.points, cv::Scalar(f.label), cv::LINE_8);
  }

  // Spurious blobs, then pixel noise, all from the seeded generator.
  std::poisson_distribution<int> blobs(config_.blob_rate);
  std::uniform_int_distribution<int> px(0, k.width - 1), py(0, k.height - 1), pr(2, 6), pc(0, 255);
  for (int b = blobs(rng); b > 0; --b) {
    const cv::Point at(px(rng), py(rng));
    const int radius = pr(rng);
    cv::circle(img, at, radius, cv::Scalar(pc(rng), pc(rng), pc(rng)), cv::FILLED);
    if (labels) cv::circle(label_img, at, radius, cv::Scalar(0), cv::FILLED);
  }
  if (labels) labels->assign(label_img.datastart, label_img.dataend);
  hal::Frame frame;
  frame.width = k.width;
  frame.height = k.height;
  frame.taken = taken;
  frame.rgb.resize(static_cast<std::size_t>(k.width * k.height * 3));
  cv::Mat out(k.height, k.width, CV_8UC3, frame.rgb.data());
  const double sigma = config_.pixel_noise * noise_scale;
  if (sigma > 0) {
    const std::size_t offset = std::uniform_int_distribution<std::size_t>(0, kNoiseOffsets)(rng);
    // One pass: each value plus its noise, rounded and saturated.
    const float* noise = noise_.data() + offset;
    const std::uint8_t* clean = img.data;
    const float scale = static_cast<float>(sigma);
    std::uint8_t* noisy = frame.rgb.data();
    const std::size_t n = frame.rgb.size();
    for (std::size_t i = 0; i < n; ++i) {
      float v = static_cast<float>(clean[i]) + scale * noise[i] + 0.5f;
      v = v < 0.0f ? 0.0f : v;
      v = v > 255.0f ? 255.0f : v;
      noisy[i] = static_cast<std::uint8_t>(static_cast<int>(v));
    }
  } else {
    img.copyTo(out);
  }
  return frame;
}

bool write_png(const hal::Frame& frame, const std::string& path) {
  cv::Mat rgb(frame.height, frame.width, CV_8UC3, const_cast<std::uint8_t*>(frame.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return cv::imwrite(path, bgr);
}

}  // namespace osm::sim
