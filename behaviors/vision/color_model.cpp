// thesis §4.5.2 — colour categories as Gaussians in YUV and their lookup table; see
// color_model.hpp.
#include "behaviors/vision/color_model.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "engine/base/input_file.hpp"
#include "engine/base/output_file.hpp"

namespace osm::vision {
namespace {

// Two-means on the examples' brightness: the midpoint between the lit and the shaded mode, or 0
// where the two lie closer than `min_apart`.
int lit_threshold(const std::vector<Eigen::Vector3d>& yuv, int min_apart) {
  double lo = 255, hi = 0;
  for (const auto& s : yuv) lo = std::min(lo, s.x()), hi = std::max(hi, s.x());
  for (int iteration = 0; iteration < 32; ++iteration) {
    const double mid = (lo + hi) / 2;
    double sum[2] = {0, 0};
    int n[2] = {0, 0};
    for (const auto& s : yuv) {
      const int side = s.x() >= mid ? 1 : 0;
      sum[side] += s.x();
      ++n[side];
    }
    if (n[0] == 0 || n[1] == 0) return 0;
    lo = sum[0] / n[0];
    hi = sum[1] / n[1];
  }
  return hi - lo >= min_apart ? static_cast<int>(std::lround((lo + hi) / 2)) : 0;
}

}  // namespace

ColorTraining read_training(const std::string& path) {
  std::istringstream in;
  try {
    in.str(read_input(path, 64u << 20, "the colour training file"));
  } catch (const InputError& e) {
    throw ColorModelError(e.what());
  }
  ColorTraining t;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream words(line);
    std::string first;
    if (!(words >> first)) continue;
    if (first == "background") {
      for (std::string name; words >> name;) t.background.insert(name);
      continue;
    }
    int r, g, b;
    std::string extra;
    if (!(words >> r >> g >> b) || (words >> extra) || r < 0 || r > 255 || g < 0 || g > 255 ||
        b < 0 || b > 255) {
      throw ColorModelError(path + ":" + std::to_string(number) +
                            ": expected LABEL R G B with values 0..255");
    }
    t.examples.push_back({first, static_cast<std::uint8_t>(r), static_cast<std::uint8_t>(g),
                          static_cast<std::uint8_t>(b)});
  }
  return t;
}

void write_training(const std::string& path, const ColorTraining& training,
                    const std::string& comment) {
  std::ostringstream out;
  out << "# OSM colour training examples (thesis §4.5.2): LABEL R G B, one labelled pixel a "
         "line.\n";
  if (!comment.empty()) out << "# " << comment << "\n";
  out << "background";
  for (const std::string& b : training.background) out << ' ' << b;
  out << "\n";
  for (const ColorExample& e : training.examples) {
    out << e.label << ' ' << int{e.r} << ' ' << int{e.g} << ' ' << int{e.b} << "\n";
  }
  try {
    write_whole(path, out.str());
  } catch (const RuntimeError& e) {
    throw ColorModelError(e.what());
  }
}

ColorModel ColorModel::train(const ColorTraining& training) {
  std::map<std::string, std::vector<Eigen::Vector3d>> by_label;  // sorted: stable indices
  for (const ColorExample& e : training.examples) {
    int y, u, v;
    to_yuv(e.r, e.g, e.b, y, u, v);
    by_label[e.label].emplace_back(y, u, v);
  }
  if (by_label.empty()) throw ColorModelError("colour training: no examples");
  if (by_label.size() > 126) throw ColorModelError("colour training: more than 126 categories");
  struct Gaussian {
    double my, mu, mv;                    // mean
    double ayy, auu, avv, ayu, ayv, auv;  // inverse covariance (symmetric)
    double log_det;
    double distance2(double y, double u, double v) const {
      const double dy = y - my, du = u - mu, dv = v - mv;
      return ayy * dy * dy + auu * du * du + avv * dv * dv +
             2 * (ayu * dy * du + ayv * dy * dv + auv * du * dv);
    }
  };
  ColorModel m;
  std::vector<Gaussian> gaussians;
  for (const auto& [label, samples] : by_label) {
    if (samples.size() < 10) {
      throw ColorModelError("colour training: '" + label + "' has " +
                            std::to_string(samples.size()) + " examples; at least 10 are needed");
    }
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& s : samples) mean += s;
    mean /= static_cast<double>(samples.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const auto& s : samples) cov += (s - mean) * (s - mean).transpose();
    cov /= static_cast<double>(samples.size() - 1);
    // A variance floor, and the table's own quantisation (cells are 4 units wide).
    cov += Eigen::Matrix3d::Identity() * (4.0 + 16.0 / 12.0);
    const Eigen::Matrix3d a = cov.inverse();
    gaussians.push_back({mean.x(), mean.y(), mean.z(), a(0, 0), a(1, 1), a(2, 2), a(0, 1), a(0, 2),
                         a(1, 2), std::log(cov.determinant())});
    m.names_.push_back(label);
    m.background_.push_back(training.background.contains(label));
    m.object_[m.names_.size() - 1] = !m.background_.back();
    if (m.object_[m.names_.size() - 1]) {
      m.lit_from_[m.names_.size() - 1] = lit_threshold(samples, kMinShading);
    }
  }
  // Each cell takes the most likely category, if its centre is within the Gaussian's reach
  // (a Mahalanobis distance of 4.5: beyond it, the colour is nothing the robot has been taught).
  constexpr double kReach2 = 4.5 * 4.5;
  m.table_.assign(std::size_t{1} << 18, kNone);
  for (int qy = 0; qy < 64; ++qy) {
    for (int qu = 0; qu < 64; ++qu) {
      for (int qv = 0; qv < 64; ++qv) {
        double best = 1e300;
        std::uint8_t chosen = kNone;
        for (std::size_t i = 0; i < gaussians.size(); ++i) {
          const double m2 = gaussians[i].distance2(qy * 4 + 1.5, qu * 4 + 1.5, qv * 4 + 1.5);
          const double score = m2 + gaussians[i].log_det;
          if (m2 < kReach2 && score < best) {
            best = score;
            chosen = static_cast<std::uint8_t>(i + 1);
          }
        }
        m.table_[cell(qy * 4, qu * 4, qv * 4)] = chosen;
      }
    }
  }
  m.by_rgb_.assign(std::size_t{1} << 18, kNone);
  for (int r = 0; r < 64; ++r) {
    for (int g = 0; g < 64; ++g) {
      for (int b = 0; b < 64; ++b) {
        int y, u, v;
        to_yuv(r * 4 + 2, g * 4 + 2, b * 4 + 2, y, u, v);
        const std::uint8_t c = m.table_[cell(y, u, v)];
        const bool shaded = m.lit_from_[c] > 0 && y < m.lit_from_[c];
        m.by_rgb_[(static_cast<std::size_t>(r) << 12) | (static_cast<std::size_t>(g) << 6) |
                  static_cast<std::size_t>(b)] = static_cast<std::uint8_t>(c | (shaded ? kShaded : 0));
      }
    }
  }
  return m;
}

std::uint8_t ColorModel::category(const std::string& name) const {
  const auto it = std::find(names_.begin(), names_.end(), name);
  return it == names_.end() ? kNone : static_cast<std::uint8_t>(it - names_.begin());
}

}  // namespace osm::vision
