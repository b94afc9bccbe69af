// The camera renderer — see renderer.hpp.
#include "sim/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "hal/camera_geometry.hpp"
#include "sim/palette.hpp"
#include "sim/scene_faces.hpp"

namespace osm::sim {
namespace {

constexpr std::size_t kNoiseOffsets = 1 << 18;

}  // namespace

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
  const hal::Intrinsics& k = intrinsics_;
  const std::vector<Face> faces = scene_faces(scene, camera, k, config_.shadows);

  // RGB, the floor's colour where nothing is drawn: one row filled, then copied (OpenCV's fill of
  // a three-channel image by a scalar took a tenth of a scenario's run at 640 x 480).
  cv::Mat img(k.height, k.width, CV_8UC3);
  for (int x = 0; x < k.width; ++x) {
    img.at<cv::Vec3b>(0, x) = cv::Vec3b(static_cast<std::uint8_t>(kFloorColor.x()),
                                        static_cast<std::uint8_t>(kFloorColor.y()),
                                        static_cast<std::uint8_t>(kFloorColor.z()));
  }
  for (int y = 1; y < k.height; ++y) img.row(0).copyTo(img.row(y));
  cv::Mat label_img;
  if (labels) label_img = cv::Mat(k.height, k.width, CV_8UC1, cv::Scalar(pixel_label("floor")));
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
