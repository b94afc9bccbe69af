// thesis §4.5.3 "Visual Mean-Shift Tracking": one object at a time, followed more robustly than
// by its segments. A template is cut from the segmenter's region: for each pixel of a blurred
// frame, four edge strengths (Sobel-like kernels: horizontal, vertical and the two diagonals) and
// the three colour values. Each new frame is blurred, the same profile computed around the last
// position, and the distance of the template centred at every nearby point — a weighted sum of
// the edge and colour differences — becomes a likelihood; mean shift moves the window to the
// likelihood-weighted mean until it settles. The confidence is the likelihood at the result; a
// confident match pulls the template a little towards what it matched, as the object's look
// drifts with the viewing angle. A camera wider than 320 pixels is followed at a whole fraction
// of its resolution no wider than that (positions are given in the camera's pixels): the
// template and the search cover the same part of the view at any resolution, for the same cost.
#pragma once
#include <opencv2/core.hpp>

#include "behaviors/vision/segmenter.hpp"
#include "hal/device_interfaces.hpp"

namespace osm::vision {

struct MeanShiftConfig {
  int search = 16;            // pixels around the last position that are scored (at 320 wide)
  double edge_weight = 0.25;  // against colour's 1 (edges are larger numbers)
  double sigma = 20.0;        // the scale of the mean squared difference a pixel
  int max_iterations = 10;
  double confidence_floor = 0.15;  // below this the result is not trusted
  double adaptation = 0.3;         // how far a confident match pulls the template to itself
};

struct MeanShiftResult {
  double x = 0, y = 0;
  double confidence = 0;
  bool ok = false;  // converged inside the image with confidence above the floor
};

class MeanShiftTracker {
 public:
  explicit MeanShiftTracker(MeanShiftConfig config = {}) : config_(config) {}
  // Cuts the template from `frame` at `region`.
  void set_template(const hal::Frame& frame, const Region& region);
  bool has_template() const { return !template_edges_.empty(); }
  MeanShiftResult track(const hal::Frame& frame);

 private:
  // The frame at the tracker's resolution (itself when it is no wider than 320).
  const hal::Frame& reduced(const hal::Frame& frame);

  MeanShiftConfig config_;
  cv::Mat template_edges_, template_colors_;  // CV_32FC4, CV_32FC3
  double x_ = 0, y_ = 0;  // the template's top-left corner in the last frame (reduced pixels)
  int shrink_ = 1;        // camera pixels per reduced pixel
  hal::Frame small_;      // the last frame, reduced
};

}  // namespace osm::vision
