// thesis §4.5.2 "Visual Segmentation" (after CMVision): each frame's pixels are classified
// through the colour lookup table and run-length encoded row by row; runs of one colour that
// touch across rows are joined (union-find), and each connected region reports its colour,
// size, centroid, bounding box and mean RGB. Background categories and unclassified pixels make
// no regions. Buffers are kept between frames: steady-state segmentation allocates nothing.
// Runs also keep the colour's surface (its lit top or its shaded sides, color_model.hpp), and a
// lit run is not joined to a shaded run above it: from above, an object's sides hang below its
// top, so a top under a shaded side is a nearer object's, hiding the foot of a farther one of the
// same colour — the two stay two regions. Each region reports its lit part, the top face.
// Where a nearer object's top meets a farther one's in the image (a cube's top corner reaching
// into the top of the disc behind it, both white), the lit part of the joined region narrows to
// a waist between two wide parts — one object's top seen from above has no waist — and the region
// is split there: the rows below the waist are the nearer object's.
#pragma once
#include <cstdint>
#include <utility>
#include <vector>

#include "behaviors/vision/color_model.hpp"
#include "hal/device_interfaces.hpp"

namespace osm::vision {

struct Region {
  std::uint8_t color = ColorModel::kNone;
  int area = 0;                        // pixels
  double cx = 0, cy = 0;               // centroid, pixels
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // bounding box, inclusive
  double r = 0, g = 0, b = 0;          // mean colour
  int label = 0;                       // the region's index in the last segmentation's label map
  int top_area = 0;                    // lit pixels (all of them for a colour without shading)
  double tcx = 0, tcy = 0;             // their centroid
};

class Segmenter {
 public:
  explicit Segmenter(const ColorModel& colors, int min_area = 40);

  const ColorModel& colors() const { return colors_; }
  // Regions smaller than this (pixels) are not reported.
  int min_area() const { return min_area_; }
  // The regions of at least min_area pixels, in raster order of their first pixel.
  const std::vector<Region>& segment(const hal::Frame& frame);
  // Whether pixel (x, y) of the last frame belongs to `region`; with `lit`, to its top face.
  bool contains(const Region& region, int x, int y) const;
  bool lit(const Region& region, int x, int y) const;
  // The category of pixel (x, y) with its surface bit (ColorModel::surface), kNone for the
  // background and outside the frame.
  std::uint8_t surface_at(int x, int y) const;
  // The region pixel (x, y) belongs to (of any size), or nullptr for the background and outside
  // the frame.
  const Region* region_at(int x, int y) const;
  // The boundary pixels of `region` (pixels of it with a 4-neighbour outside it), in raster
  // order — the edge points for shape recognition.
  std::vector<std::pair<int, int>> boundary(const Region& region) const;
  // The boundary pixels of the region's top face.
  std::vector<std::pair<int, int>> top_boundary(const Region& region) const;

 private:
  struct Run {
    int y, x0, x1;       // inclusive
    std::uint8_t color;  // the category with its surface bit
    int parent;
    double r, g, b;  // colour sums
  };
  int find(int i);
  // segment()'s stages: the runs of each row, the regions they form, each region's statistics.
  void encode_runs(const hal::Frame& frame);
  int label_regions();
  void gather(int regions);
  // Splits region `slot` at its lit waist, the rows below it becoming region `next`; 1 if it did.
  int split_at_waist(int slot, int next);
  // A waist: a row whose lit width is at most kWaist of the widest rows above and below it,
  // both at least kWaistSides pixels wide, with min_area lit pixels on either side.
  static constexpr double kWaist = 0.5;
  static constexpr int kWaistSides = 12;
  // The run covering pixel (x, y), or -1.
  int run_at(int x, int y) const;
  template <typename Inside>
  std::vector<std::pair<int, int>> edge_of(const Region& region, Inside inside) const;

  const ColorModel& colors_;
  int min_area_;
  int width_ = 0, height_ = 0;
  std::vector<std::uint8_t> row_;  // the categories of the row being encoded
  std::vector<Run> runs_;
  std::vector<int> row_start_;   // first run of each row; row_start_[height] = runs_.size()
  std::vector<int> region_of_;   // per root run: index into regions_, or -1
  std::vector<int> run_region_;  // per run: its region, or -1
  std::vector<int> first_run_;   // per region: its first run (raster order)
  std::vector<std::pair<int, int>> rows_;  // per region before splitting: first and last row
  std::vector<int> width_of_row_, widest_above_, lit_above_;  // split_at_waist's, per row
  std::vector<Region> all_, regions_;
};

}  // namespace osm::vision
