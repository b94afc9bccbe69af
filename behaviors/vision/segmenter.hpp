// thesis §4.5.2 "Visual Segmentation" (after CMVision): each frame's pixels are classified
// through the colour lookup table and run-length encoded row by row; runs of one colour that
// touch across rows are joined (union-find), and each connected region reports its colour,
// size, centroid, bounding box and mean RGB. Background categories and unclassified pixels make
// no regions. Buffers are kept between frames: steady-state segmentation allocates nothing.
#pragma once
#include <cstdint>
#include <vector>

#include "behaviors/vision/color_model.hpp"
#include "hal/devices.hpp"

namespace osm::vision {

struct Region {
  std::uint8_t color = ColorModel::kNone;
  int area = 0;                        // pixels
  double cx = 0, cy = 0;               // centroid, pixels
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // bounding box, inclusive
  double r = 0, g = 0, b = 0;          // mean colour
  int label = 0;                       // the region's index in the last segmentation's label map
};

class Segmenter {
 public:
  explicit Segmenter(const ColorModel& colors, int min_area = 40);

  // The regions of at least min_area pixels, in raster order of their first pixel.
  const std::vector<Region>& segment(const hal::Frame& frame);
  // Whether pixel (x, y) of the last frame belongs to `region`.
  bool contains(const Region& region, int x, int y) const;
  // The boundary pixels of `region` (pixels of it with a 4-neighbour outside it), in raster
  // order — the edge points for shape recognition.
  std::vector<std::pair<int, int>> boundary(const Region& region) const;

 private:
  struct Run {
    int y, x0, x1;  // inclusive
    std::uint8_t color;
    int parent;
    double r, g, b;  // colour sums
  };
  int find(int i);

  const ColorModel& colors_;
  int min_area_;
  int width_ = 0, height_ = 0;
  std::vector<std::uint8_t> row_;  // the categories of the row being encoded
  std::vector<Run> runs_;
  std::vector<int> row_start_;   // first run of each row; row_start_[height] = runs_.size()
  std::vector<int> region_of_;   // per root run: index into regions_, or -1
  std::vector<int> run_region_;  // per run: its region, or -1
  std::vector<Region> all_, regions_;
};

}  // namespace osm::vision
