// `osm train colors|shapes`: the training files of the segmenter's colour categories (thesis
// §4.5.2) and of the shape recognizer (§4.5.4). Colours come from labelled images — an image and
// a label image whose pixel values index the standard label list — or from scenes the simulator
// renders and labels itself (the simulated stand-in for clicking on camera images, as Trisk's
// trainers did); shapes come from rendered scenes, each object's region segmented with the
// colour model and its edge sampled.
#include <cstdint>
#include <cstdio>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <string>
#include <vector>

#include "behaviors/vision/color_model.hpp"
#include "behaviors/vision/segmenter.hpp"
#include "behaviors/vision/shape_context.hpp"
#include "engine/base/input_file.hpp"
#include "hal/arm.hpp"
#include "hal/camera_geometry.hpp"
#include "sim/palette.hpp"
#include "sim/renderer.hpp"
#include "sim/trisk.hpp"
#include "tools/cli/args.hpp"
#include "tools/cli/commands.hpp"
#include "tools/cli/data.hpp"

namespace osm::cli {
namespace {

constexpr const char* kUsage =
    "usage: osm train colors --out FILE [--per-label N] (--render SCENES [--seed S] | IMAGE "
    "LABELS...)\n"
    "       osm train shapes --out FILE --render SCENES [--seed S]\n"
    "\n"
    "shapes: writes the shape recognizer's training file: per object of a rendered scene, its\n"
    "label (block, ball, cylinder, apple) and its region's sampled edge points.\n"
    "colors:\n"
    "Writes the segmenter's colour training file: LABEL R G B examples sampled evenly from\n"
    "labelled pixels (pixels on a label's border are left out).\n"
    "  IMAGE LABELS     pairs of PNGs: an RGB image and an 8-bit label image of the same size\n"
    "                   whose values index: none floor table robot red green blue yellow white\n"
    "                   black gray orange purple brown (0 = none = unlabelled)\n"
    "  --render SCENES  instead, render and label that many random scenes of objects in every\n"
    "                   trained colour, with the arm over the table\n"
    "  --seed S         the random scenes' seed (1)\n"
    "  --per-label N    examples kept per label (300)\n"
    "floor, table and robot are written as background categories.\n";

const std::vector<std::string> kObjectColors = {"red",   "green", "blue", "yellow",
                                                "white", "black", "gray"};

struct Labelled {
  std::vector<std::uint8_t> rgb, labels;
  int width = 0, height = 0;
  std::vector<std::pair<std::string, Eigen::Vector2d>> objects;  // shape label, centre pixel
};

const char* shape_label(sim::Shape s) {
  switch (s) {
    case sim::Shape::Box: return "block";
    case sim::Shape::Sphere: return "ball";
    case sim::Shape::Cylinder: return "cylinder";
    case sim::Shape::Apple: return "apple";
  }
  return "";
}

// Renders `count` random scenes, each with one object of every colour.
std::vector<Labelled> render_scenes(int count, std::uint32_t seed) {
  const hal::RobotModel model = hal::RobotModel::load(model_path());
  const hal::Chain arm = model.chain("torso", "tool");
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> x(0.32, 0.70), y(-0.25, 0.25), yaw(-1.5, 1.5),
      size(0.025, 0.065), height(0.12, 0.35), aspect(1.0, 2.0);
  std::vector<Labelled> out;
  for (int i = 0; i < count; ++i) {
    sim::Scene scene(model, {.seed = static_cast<std::uint32_t>(seed + i)});
    const std::vector<double> seed_q = {0.0, 0.5, 1.5, 0.0, 1.0, 0.0};
    // The arm reaches down at one side of the table, in view but clear of the objects.
    const double side = i % 2 == 0 ? 1.0 : -1.0;
    const Eigen::Vector3d hand(0.35 + 0.1 * (i % 3), side * 0.38, height(rng));
    const hal::IkResult ik = arm.inverse(hal::from_above(hand), seed_q);
    const std::vector<std::string> joints = arm.movable_names();
    for (std::size_t j = 0; j < joints.size(); ++j) scene.actuator(joints[j]).target = ik.q[j];
    scene.actuator("neck_pan").target = hal::kLookAtTable[0];
    scene.actuator("neck_tilt").target = hal::kLookAtTable[1];
    for (int step = 0; step < 1000; ++step) scene.step();  // the arm in place first
    std::vector<Eigen::Vector2d> placed;
    for (std::size_t c = 0; c < kObjectColors.size(); ++c) {
      Eigen::Vector2d at;
      do at = {x(rng), y(rng)};
      while (std::any_of(placed.begin(), placed.end(),
                         [&](const Eigen::Vector2d& p) { return (p - at).norm() < 0.11; }));
      placed.push_back(at);
      const double s = size(rng);
      const auto shape = static_cast<sim::Shape>((i + static_cast<int>(c)) % 4);
      scene.add_object({.id = kObjectColors[c] + std::to_string(c),
                        .shape = shape,
                        .size = shape == sim::Shape::Box ? Eigen::Vector3d(s, s, s)
                                : shape == sim::Shape::Cylinder
                                    ? Eigen::Vector3d(s / 2, 0, s * aspect(rng))
                                    : Eigen::Vector3d(s / 2 + 0.005, 0, 0),
                        .color = kObjectColors[c],
                        .at = at,
                        .yaw = yaw(rng)});
    }
    for (int step = 0; step < 300; ++step) scene.step();
    const sim::Renderer renderer;
    std::mt19937_64 noise(seed * 7919 + static_cast<std::uint64_t>(i));
    Labelled l;
    const hal::Frame f =
        renderer.render(scene, scene.link_pose("camera"), 0, noise, 1.0, &l.labels);
    l.rgb = f.rgb;
    l.width = f.width;
    l.height = f.height;
    for (const sim::Scene::ObjectState& o : scene.objects()) {
      if (const auto px = hal::project(renderer.intrinsics(), scene.link_pose("camera"),
                                       o.pose.translation())) {
        l.objects.emplace_back(shape_label(o.spec.shape), *px);
      }
    }
    out.push_back(std::move(l));
  }
  return out;
}

// A PNG of at most kMaxSide pixels each way, decoded; refused before decoding when its header
// says it is larger (a small file can hold a huge image) or it is no PNG.
constexpr std::uint32_t kMaxSide = 4096;

cv::Mat read_png(const std::string& path, int flags) {
  const std::string bytes = read_input(path, 64u << 20, "the image");
  const auto* b = reinterpret_cast<const unsigned char*>(bytes.data());
  auto be32 = [&](std::size_t at) {
    return std::uint32_t{b[at]} << 24 | std::uint32_t{b[at + 1]} << 16 |
           std::uint32_t{b[at + 2]} << 8 | std::uint32_t{b[at + 3]};
  };
  if (bytes.size() < 24 || bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0 ||
      bytes.compare(12, 4, "IHDR") != 0) {
    throw InputError(path + ": not a PNG image");
  }
  const std::uint32_t width = be32(16), height = be32(20);
  if (width == 0 || height == 0 || width > kMaxSide || height > kMaxSide) {
    throw InputError(path + ": a PNG of " + std::to_string(width) + "x" + std::to_string(height) +
                     " pixels; at most " + std::to_string(kMaxSide) + " each way are read");
  }
  cv::Mat image = cv::imdecode(
      cv::Mat(1, static_cast<int>(bytes.size()), CV_8U, const_cast<char*>(bytes.data())), flags);
  if (image.empty()) throw InputError(path + ": cannot decode the PNG image");
  return image;
}

bool read_labelled(const std::string& image, const std::string& labels, Labelled& out) {
  cv::Mat bgr, lab;
  try {
    bgr = read_png(image, cv::IMREAD_COLOR);
    lab = read_png(labels, cv::IMREAD_GRAYSCALE);
  } catch (const InputError& e) {
    return std::fprintf(stderr, "osm train: %s\n", e.what()), false;
  }
  if (lab.size() != bgr.size()) {
    std::fprintf(stderr, "osm train: %s and %s differ in size\n", image.c_str(), labels.c_str());
    return false;
  }
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  out.width = rgb.cols;
  out.height = rgb.rows;
  out.rgb.assign(rgb.datastart, rgb.dataend);
  out.labels.assign(lab.datastart, lab.dataend);
  return true;
}

// Every labelled pixel away from its label's border, by label; then `per_label` evenly spaced.
vision::ColorTraining sample(const std::vector<Labelled>& images, std::size_t per_label) {
  const std::vector<std::string>& names = sim::pixel_labels();
  std::map<std::string, std::vector<vision::ColorExample>> by_label;
  for (const Labelled& l : images) {
    for (int y = 1; y + 1 < l.height; ++y) {
      for (int x = 1; x + 1 < l.width; ++x) {
        const std::size_t i = static_cast<std::size_t>(y * l.width + x);
        const std::uint8_t k = l.labels[i];
        if (k == 0 || k >= names.size()) continue;
        const std::size_t w = static_cast<std::size_t>(l.width);
        if (l.labels[i - 1] != k || l.labels[i + 1] != k || l.labels[i - w] != k ||
            l.labels[i + w] != k) {
          continue;
        }
        by_label[names[k]].push_back({names[k], l.rgb[i * 3], l.rgb[i * 3 + 1], l.rgb[i * 3 + 2]});
      }
    }
  }
  vision::ColorTraining t;
  t.background = {"floor", "table", "robot"};
  for (const auto& [label, all] : by_label) {
    const std::size_t n = std::min(per_label, all.size());
    for (std::size_t j = 0; j < n; ++j) t.examples.push_back(all[j * all.size() / n]);
  }
  return t;
}

// What each rendered shape's top is: a box's square, a cylinder's round; a ball and an apple
// have none apart from their sides.
std::map<std::string, vision::TopShape> shape_tops() {
  std::map<std::string, vision::TopShape> tops;
  for (const sim::Shape s :
       {sim::Shape::Box, sim::Shape::Sphere, sim::Shape::Cylinder, sim::Shape::Apple}) {
    tops[shape_label(s)] = s == sim::Shape::Box        ? vision::TopShape::Square
                           : s == sim::Shape::Cylinder ? vision::TopShape::Round
                                                       : vision::TopShape::None;
  }
  return tops;
}

// Each object's region (the one under its centre), its edge sampled.
std::vector<vision::ShapeExample> shape_examples(const std::vector<Labelled>& images) {
  const vision::ColorModel colors =
      vision::ColorModel::load(behaviors_dir() + "/vision/colors.train");
  vision::Segmenter segmenter(colors);
  std::vector<vision::ShapeExample> out;
  for (const Labelled& l : images) {
    const hal::Frame frame{l.width, l.height, l.rgb, 0};
    const std::vector<vision::Region>& regions = segmenter.segment(frame);
    for (const auto& [label, px] : l.objects) {
      const int x = static_cast<int>(std::lround(px.x())),
                y = static_cast<int>(std::lround(px.y()));
      for (const vision::Region& r : regions) {
        if (!segmenter.contains(r, x, y)) continue;
        out.push_back({label, vision::sample_edge(segmenter.boundary(r))});
        break;
      }
    }
  }
  return out;
}

}  // namespace

int train(std::span<const std::string_view> args) {
  std::string model, out;
  int scenes = 0;
  std::uint32_t seed = 1;
  std::size_t per_label = 300;
  std::vector<std::string> files;
  Args command("train", kUsage);
  CLI::App& app = command.app();
  app.add_option("MODEL", model)->required()->check(CLI::IsMember({"colors", "shapes"}));
  app.add_option("FILES", files);
  app.add_option("--out", out)->required();
  app.add_option("--render", scenes)->check(CLI::Range(1, 1000));
  app.add_option("--seed", seed)->check(CLI::Range(0L, 1L << 31));
  app.add_option("--per-label", per_label)->check(CLI::Range(10, 100000));
  if (const std::optional<int> done = command.parse(args)) return *done;
  const bool shapes = model == "shapes";
  if ((scenes == 0) == files.empty() || files.size() % 2 != 0 || (shapes && scenes == 0)) {
    return command.refuse(shapes ? "shapes come from --render N"
                                 : "either --render N or IMAGE LABELS pairs, not both");
  }
  std::vector<Labelled> images;
  if (scenes > 0) {
    images = render_scenes(scenes, seed);
  } else {
    for (std::size_t i = 0; i < files.size(); i += 2) {
      Labelled l;
      if (!read_labelled(files[i], files[i + 1], l)) return 2;
      images.push_back(std::move(l));
    }
  }
  if (shapes) {
    const vision::ShapeTraining training{shape_examples(images), shape_tops()};
    write_shape_training(
        out, training,
        "osm train shapes --render " + std::to_string(scenes) + " --seed " + std::to_string(seed));
    std::printf("%zu shape examples written to %s\n", training.examples.size(), out.c_str());
    return 0;
  }
  const vision::ColorTraining t = sample(images, per_label);
  try {
    vision::ColorModel::train(t);  // refuses a label with too few examples
    write_training(
        out, t,
        scenes > 0 ? "osm train colors --render " + std::to_string(scenes) + " --seed " +
                         std::to_string(seed)
                   : "osm train colors from " + std::to_string(images.size()) + " labelled images");
  } catch (const vision::ColorModelError& e) {
    std::fprintf(stderr, "osm train: %s\n", e.what());
    return 2;
  }
  std::printf("%zu examples of %zu labels written to %s\n", t.examples.size(),
              t.examples.size() / std::max<std::size_t>(1, per_label), out.c_str());
  return 0;
}

}  // namespace osm::cli
