// thesis §4.5.4 — shape contexts; see shape_context.hpp.
#include "behaviors/vision/shape_context.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "engine/base/input_file.hpp"
#include "engine/base/output_file.hpp"

namespace osm::vision {

std::vector<std::pair<int, int>> sample_edge(const std::vector<std::pair<int, int>>& edge) {
  std::vector<std::pair<int, int>> out;
  if (edge.empty()) return out;
  double cx = 0, cy = 0;
  for (const auto& [x, y] : edge) cx += x, cy += y;
  cx /= static_cast<double>(edge.size());
  cy /= static_cast<double>(edge.size());
  std::vector<std::pair<double, std::pair<int, int>>> around;
  for (const auto& p : edge) around.push_back({std::atan2(p.second - cy, p.first - cx), p});
  std::sort(around.begin(), around.end());
  for (int i = 0; i < kShapePoints; ++i) {
    out.push_back(around[static_cast<std::size_t>(i) * around.size() / kShapePoints].second);
  }
  return out;
}

ShapeContext shape_context(const std::vector<std::pair<int, int>>& edge) {
  const std::vector<std::pair<int, int>> pts = sample_edge(edge);
  ShapeContext sc;
  if (pts.size() < 2) return sc;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const auto& [x, y] : pts) centre += Eigen::Vector2d(x, y);
  centre /= static_cast<double>(pts.size());
  double mean = 0;
  for (const auto& a : pts) {
    for (const auto& b : pts) mean += std::hypot(a.first - b.first, a.second - b.second);
  }
  mean /= static_cast<double>(pts.size() * (pts.size() - 1));
  if (mean <= 0) return sc;
  for (const auto& a : pts) {
    const Eigen::Vector2d p(a.first, a.second);
    const Eigen::Vector2d in = centre - p;
    const double reference = in.norm() > 1e-9 ? std::atan2(in.y(), in.x()) : 0.0;
    PointHistogram h{};
    for (const auto& b : pts) {
      if (&a == &b) continue;
      const Eigen::Vector2d d = Eigen::Vector2d(b.first, b.second) - p;
      const double r = d.norm() / mean;
      const int ring = r < 0.25 ? 0 : r < 0.5 ? 1 : r < 1.0 ? 2 : r < 2.0 ? 3 : 4;
      double angle = std::atan2(d.y(), d.x()) - reference;
      angle -= 2 * M_PI * std::floor(angle / (2 * M_PI));
      const int slice = std::min(kSlices - 1, static_cast<int>(angle / (2 * M_PI) * kSlices));
      h[static_cast<std::size_t>(ring * kSlices + slice)] += 1;
    }
    for (std::size_t i = 0; i < h.size(); ++i) {
      h[i] /= static_cast<float>(pts.size() - 1);
      sc.overall[i] += h[i] / static_cast<float>(pts.size());
    }
    sc.points.push_back(h);
  }
  return sc;
}

namespace {

double chi2(const PointHistogram& a, const PointHistogram& b) {
  double d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double s = a[i] + b[i];
    if (s > 0) d += (a[i] - b[i]) * (a[i] - b[i]) / s;
  }
  return d / 2;
}

double one_way(const ShapeContext& a, const ShapeContext& b) {
  double total = 0;
  for (const PointHistogram& h : a.points) {
    double best = 1e300;
    for (const PointHistogram& g : b.points) best = std::min(best, chi2(h, g));
    total += best;
  }
  return total / static_cast<double>(std::max<std::size_t>(1, a.points.size()));
}

}  // namespace

double shape_distance(const ShapeContext& a, const ShapeContext& b) {
  if (a.points.empty() || b.points.empty()) return 1e9;
  return (one_way(a, b) + one_way(b, a)) / 2;
}

const char* top_name(TopShape top) {
  switch (top) {
    case TopShape::Square: return "square";
    case TopShape::Round: return "round";
    case TopShape::None: return "none";
    case TopShape::Unknown: break;
  }
  return "unknown";
}

ShapeTraining read_shape_training(const std::string& path) {
  std::istringstream in;
  try {
    in.str(read_input(path, 64u << 20, "the shape training file"));
  } catch (const InputError& e) {
    throw ShapeModelError(e.what());
  }
  ShapeTraining out;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream words(line);
    ShapeExample e;
    if (!(words >> e.label)) continue;
    if (e.label == "top") {
      std::string label, top, extra;
      words >> label >> top;
      const TopShape tops[] = {TopShape::Square, TopShape::Round, TopShape::None};
      const auto* t = std::find_if(std::begin(tops), std::end(tops),
                                   [&](TopShape s) { return top == top_name(s); });
      if (label.empty() || t == std::end(tops) || (words >> extra)) {
        throw ShapeModelError(path + ":" + std::to_string(number) +
                              ": expected top LABEL square|round|none");
      }
      out.tops[label] = *t;
      continue;
    }
    for (int x, y; words >> x >> y;) e.edge.emplace_back(x, y);
    if (!words.eof() || e.edge.size() < 8) {
      throw ShapeModelError(path + ":" + std::to_string(number) +
                            ": expected LABEL and at least 8 pairs of whole-number x y");
    }
    out.examples.push_back(std::move(e));
  }
  return out;
}

void write_shape_training(const std::string& path, const ShapeTraining& training,
                          const std::string& comment) {
  std::ostringstream out;
  out << "# OSM shape training examples (thesis §4.5.4): each category's top, then LABEL and\n"
         "# sampled edge points x y.\n";
  if (!comment.empty()) out << "# " << comment << "\n";
  for (const auto& [label, top] : training.tops) out << "top " << label << ' ' << top_name(top) << "\n";
  for (const ShapeExample& e : training.examples) {
    out << e.label;
    for (const auto& [x, y] : e.edge) out << ' ' << x << ' ' << y;
    out << "\n";
  }
  try {
    write_whole(path, out.str());
  } catch (const RuntimeError& e) {
    throw ShapeModelError(e.what());
  }
}

ShapeModel::ShapeModel(const ShapeTraining& training) {
  std::map<std::string, std::vector<ShapeContext>> by_label;  // sorted: stable order
  for (const ShapeExample& e : training.examples) by_label[e.label].push_back(shape_context(e.edge));
  if (by_label.empty()) throw ShapeModelError("shape training: no examples");
  for (auto& [label, contexts] : by_label) {
    labels_.push_back(label);
    examples_.push_back(std::move(contexts));
    const auto top = training.tops.find(label);
    tops_.push_back(top == training.tops.end() ? TopShape::Unknown : top->second);
  }
}

ShapeGuess ShapeModel::recognize(const std::vector<std::pair<int, int>>& edge,
                                 TopShape top) const {
  constexpr std::size_t kShortlist = 3;  // examples per category compared in full
  const bool narrowed =
      top != TopShape::Unknown && std::find(tops_.begin(), tops_.end(), top) != tops_.end();
  const ShapeContext sc = shape_context(edge);
  std::vector<double> nearest(labels_.size(), 1e300);
  std::vector<std::pair<double, std::size_t>> order;
  for (std::size_t l = 0; l < labels_.size(); ++l) {
    if (narrowed && tops_[l] != top) continue;
    order.clear();
    for (std::size_t i = 0; i < examples_[l].size(); ++i) {
      order.emplace_back(chi2(sc.overall, examples_[l][i].overall), i);
    }
    const std::size_t n = std::min(kShortlist, order.size());
    std::partial_sort(order.begin(), order.begin() + static_cast<long>(n), order.end());
    for (std::size_t k = 0; k < n; ++k) {
      nearest[l] = std::min(nearest[l], shape_distance(sc, examples_[l][order[k].second]));
    }
  }
  // Probabilities: a softmax of the negated distances, at a temperature of 0.02 (χ² units).
  const double lowest = *std::min_element(nearest.begin(), nearest.end());
  double sum = 0;
  std::size_t best = 0;
  for (std::size_t l = 0; l < nearest.size(); ++l) {
    if (nearest[l] >= 1e300) continue;
    sum += std::exp(-(nearest[l] - lowest) / 0.02);
    if (nearest[l] < nearest[best]) best = l;
  }
  return {labels_[best], 1.0 / sum};
}

}  // namespace osm::vision
