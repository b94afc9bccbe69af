// thesis §4.7.2 "Coordinate Transformation", §4.5.4: what the lit top of a region tells about its
// object. The light comes from above, so a block's or a disc's top is the region's lit part and
// its sides the shaded part below it (segmenter.hpp). Taken to the plane of the top, the top's
// outline is the object's true horizontal section, whatever the perspective: its smallest
// rectangle gives the yaw of a block's faces and the object's width, and how much of that
// rectangle the outline fills tells a square top (1) from a round one (π/4) — a cue that holds
// at a dozen pixels, where silhouettes alone do not. The top's height is measured where the
// side below it reaches the table in plain view: the ray through the top's near edge passes
// above the side's foot at that height — or, for an object on another whose top it hides, where
// the side of the one below reaches the table; for one on a larger top, on that top.
#pragma once
#include <Eigen/Geometry>
#include <optional>

#include "behaviors/vision/segmenter.hpp"
#include "behaviors/vision/shape_context.hpp"
#include "hal/camera_geometry.hpp"

namespace osm::vision {

struct TopFace {
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();  // the top's centroid in the image
  double side_share = 0;  // the region's pixels that are shaded sides (0: no top seen apart)
};

// The region's top, if its colour shows shading and it has a lit part apart from a shaded one.
std::optional<TopFace> top_face(const Segmenter& segmenter, const Region& region);

// Whether the region's top is hidden by an object standing on it: its colour shows shading,
// another region meets its upper edge in most of its middle columns (the foot of the one on it),
// and at least `hidden_share` of it is in shade or its top shows on both sides of that one's foot
// (a smaller object on it). Its lit pixels are corners or a rim of its top left uncovered: they
// tell neither its shape nor its width.
bool top_covered(const Segmenter& segmenter, const Region& region, double hidden_share);

// How high the top is above what the object stands on, and how high that is.
struct TopHeight {
  double height = 0;   // the top above the support (m)
  double support = 0;  // the support above the table (m)
};
// The top's height, measured in the columns around the top's centroid: where the side's foot is
// seen against the background, above `support` (the plane the object stands on); where it meets
// at once the side of another region — no top of that one between them: this object hides it,
// standing on it; a reported region, of another colour that shows shading — that one is
// measured the same way down to its own foot (and so on down a pile), and the object stands on
// its top. A foot against another's lit top stands on that larger top when it shows on both
// sides of the object further back than the foot — the larger one is measured down to its own
// foot, and the object stands on its top; else a nearer object hides the foot: not measured.
// The median of the columns' tops and of their supports; the support only where most of the
// columns stand on a pile.
std::optional<TopHeight> top_height(const Segmenter& segmenter, const Region& region,
                                    const hal::Intrinsics& k, const Eigen::Isometry3d& camera,
                                    double support);

// The top's outline on the plane `height` above the table: the smallest rectangle around it.
struct TopOutline {
  double yaw = 0;         // of the rectangle, in [-π/4, π/4)
  double width = 0;       // its shorter side (m)
  double length = 0;      // its longer side
  double squareness = 0;  // the outline's convex area over the rectangle's: 1 square, π/4 round
};
std::optional<TopOutline> top_outline(const Segmenter& segmenter, const Region& region,
                                      const hal::Intrinsics& k, const Eigen::Isometry3d& camera,
                                      double height);

// What the top says of the shape: no flat top when less than `sides_seen` of the region is in
// shade (a ball), else a square top when its outline fills `square_top` of its rectangle, else
// a round one.
inline TopShape top_shape(double side_share, double squareness, double sides_seen,
                          double square_top) {
  if (side_share < sides_seen) return TopShape::None;
  return squareness >= square_top ? TopShape::Square : TopShape::Round;
}

}  // namespace osm::vision
