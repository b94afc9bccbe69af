// thesis §4.5.4 "Shape Recognition": shape contexts (Belongie, Malik and Puzicha). A region's
// edge points are ordered around its centre and sampled evenly at a fixed count; each sampled
// point gets a bulls-eye histogram — five log-spaced rings (distance relative to the shape's mean
// point distance; Trisk used three, five tell a block's corners from a ball) by eight slices
// (angle from the direction to the shape's centre, so the descriptor does not turn with the
// shape) — of where the other points fall. Two shapes are as far apart as their points' histograms
// are from their best matches (χ², both ways). Categories are trained from example shapes;
// recognition gives a probability per category from the distance to each category's nearest example
// (the full distance is taken to the few examples per category whose mean histograms are nearest).
// Each category may also declare its top (a block's is square, a cylinder's round, a ball has
// none apart from its sides): what the region's lit top shows (top_face.hpp) then narrows the
// categories the silhouette is compared with — a cue that holds at a dozen pixels, where
// silhouettes alone confuse a cube with a disc.
#pragma once
#include <Eigen/Core>
#include <array>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "engine/base/errors.hpp"

namespace osm::vision {

class ShapeModelError : public osm::RuntimeError {
 public:
  using osm::RuntimeError::RuntimeError;
};

inline constexpr int kShapePoints = 32;
inline constexpr int kRings = 5, kSlices = 8;
using PointHistogram = std::array<float, kRings * kSlices>;

struct ShapeContext {
  std::vector<PointHistogram> points;  // one per sampled edge point
  PointHistogram overall{};            // their mean: a cheap first comparison
};

// From edge points (pixels, any order).
ShapeContext shape_context(const std::vector<std::pair<int, int>>& edge);
double shape_distance(const ShapeContext& a, const ShapeContext& b);

struct ShapeExample {
  std::string label;
  std::vector<std::pair<int, int>> edge;  // sampled edge points
};

// What a region's lit top shows: a square or a round flat top above shaded sides, no flat top
// (lit all over: a ball), or nothing to tell (a colour whose shading does not show).
enum class TopShape { Unknown, Square, Round, None };
const char* top_name(TopShape top);  // "square", "round", "none", "unknown"

struct ShapeTraining {
  std::vector<ShapeExample> examples;
  std::map<std::string, TopShape> tops;  // the categories that declare their top
};

// Training file: `top LABEL square|round|none` lines, then one example a line,
// `LABEL x1 y1 x2 y2 …`; `#` starts a comment.
ShapeTraining read_shape_training(const std::string& path);
void write_shape_training(const std::string& path, const ShapeTraining& training,
                          const std::string& comment);

struct ShapeGuess {
  std::string label;
  double probability = 0;
};

class ShapeModel {
 public:
  explicit ShapeModel(const ShapeTraining& training);
  static ShapeModel load(const std::string& path) { return ShapeModel(read_shape_training(path)); }
  // The most likely category and its probability (a softmax over the nearest distances), among
  // the categories whose declared top is `top` (all of them when it is Unknown, or when none
  // declares it).
  ShapeGuess recognize(const std::vector<std::pair<int, int>>& edge,
                       TopShape top = TopShape::Unknown) const;
  const std::vector<std::string>& labels() const { return labels_; }

 private:
  std::vector<std::string> labels_;
  std::vector<std::vector<ShapeContext>> examples_;  // by label
  std::vector<TopShape> tops_;                       // by label
};

// kShapePoints of `edge`, ordered by angle around their centre and evenly spaced.
std::vector<std::pair<int, int>> sample_edge(const std::vector<std::pair<int, int>>& edge);

}  // namespace osm::vision
