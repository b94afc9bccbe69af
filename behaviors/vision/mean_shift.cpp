// thesis §4.5.3 — mean-shift tracking over edge and colour profiles; see mean_shift.hpp.
#include "behaviors/vision/mean_shift.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace osm::vision {
namespace {

// The blurred colour and the four edge strengths of `rect` of the frame (inside it).
void profile(const hal::Frame& frame, cv::Rect rect, cv::Mat& edges, cv::Mat& colors) {
  const cv::Mat rgb(frame.height, frame.width, CV_8UC3,
                    const_cast<std::uint8_t*>(frame.rgb.data()));
  const cv::Rect padded = cv::Rect(rect.x - 3, rect.y - 3, rect.width + 6, rect.height + 6) &
                          cv::Rect(0, 0, frame.width, frame.height);
  cv::Mat patch;
  rgb(padded).convertTo(patch, CV_32FC3);
  cv::GaussianBlur(patch, patch, cv::Size(5, 5), 1.2);
  cv::Mat gray;
  cv::cvtColor(patch, gray, cv::COLOR_RGB2GRAY);
  static const float kernels[4][9] = {{-1, -2, -1, 0, 0, 0, 1, 2, 1},
                                      {-1, 0, 1, -2, 0, 2, -1, 0, 1},
                                      {0, 1, 2, -1, 0, 1, -2, -1, 0},
                                      {-2, -1, 0, -1, 0, 1, 0, 1, 2}};
  std::vector<cv::Mat> channels;
  for (const auto& k : kernels) {
    cv::Mat out;
    cv::filter2D(gray, out, CV_32F, cv::Mat(3, 3, CV_32F, const_cast<float*>(k)));
    channels.push_back(cv::abs(out));
  }
  cv::Mat all;
  cv::merge(channels, all);
  const cv::Rect inner = rect - padded.tl();
  edges = all(inner).clone();
  colors = patch(inner).clone();
}

}  // namespace

const hal::Frame& MeanShiftTracker::reduced(const hal::Frame& frame) {
  shrink_ = std::max(1, frame.width / 320);
  if (shrink_ == 1) return frame;
  const cv::Mat full(frame.height, frame.width, CV_8UC3,
                     const_cast<std::uint8_t*>(frame.rgb.data()));
  small_.width = frame.width / shrink_;
  small_.height = frame.height / shrink_;
  small_.taken = frame.taken;
  small_.rgb.resize(static_cast<std::size_t>(small_.width * small_.height * 3));
  cv::Mat out(small_.height, small_.width, CV_8UC3, small_.rgb.data());
  cv::resize(full(cv::Rect(0, 0, small_.width * shrink_, small_.height * shrink_)), out,
             out.size(), 0, 0, cv::INTER_AREA);
  return small_;
}

void MeanShiftTracker::set_template(const hal::Frame& camera_frame, const Region& region) {
  const hal::Frame& frame = reduced(camera_frame);
  const int x0 = region.x0 / shrink_, y0 = region.y0 / shrink_;
  const cv::Rect rect = cv::Rect(x0, y0, std::max(1, region.x1 / shrink_ - x0 + 1),
                                 std::max(1, region.y1 / shrink_ - y0 + 1)) &
                        cv::Rect(0, 0, frame.width, frame.height);
  profile(frame, rect, template_edges_, template_colors_);
  x_ = rect.x;
  y_ = rect.y;
}

MeanShiftResult MeanShiftTracker::track(const hal::Frame& camera_frame) {
  MeanShiftResult out;
  if (!has_template()) return out;
  const hal::Frame& frame = reduced(camera_frame);
  const int tw = template_edges_.cols, th = template_edges_.rows, s = config_.search;
  const cv::Rect area(static_cast<int>(std::lround(x_)) - s, static_cast<int>(std::lround(y_)) - s,
                      tw + 2 * s, th + 2 * s);
  if ((area & cv::Rect(3, 3, frame.width - 6, frame.height - 6)) != area) return out;
  cv::Mat edges, colors;
  profile(frame, area, edges, colors);
  cv::Mat de, dc;
  cv::matchTemplate(edges, template_edges_, de, cv::TM_SQDIFF);
  cv::matchTemplate(colors, template_colors_, dc, cv::TM_SQDIFF);
  const cv::Mat distance = (de * config_.edge_weight + dc) / static_cast<double>(tw * th);
  cv::Mat likelihood;
  cv::exp(distance / (-2.0 * config_.sigma * config_.sigma), likelihood);
  // Mean shift over the likelihood map from the last position (the map's centre), with a kernel
  // a third of the search wide.
  double cx = s, cy = s;
  const int radius = std::max(2, s / 3);
  for (int it = 0; it < config_.max_iterations; ++it) {
    double sw = 0, sx = 0, sy = 0;
    const int y0 = std::max(0, static_cast<int>(cy) - radius);
    const int y1 = std::min(likelihood.rows - 1, static_cast<int>(cy) + radius);
    const int x0 = std::max(0, static_cast<int>(cx) - radius);
    const int x1 = std::min(likelihood.cols - 1, static_cast<int>(cx) + radius);
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const double w = likelihood.at<float>(y, x);
        sw += w, sx += w * x, sy += w * y;
      }
    }
    if (sw <= 1e-12) return out;
    const double nx = sx / sw, ny = sy / sw;
    const bool settled = std::hypot(nx - cx, ny - cy) < 0.25;
    cx = nx, cy = ny;
    if (settled) break;
  }
  out.confidence =
      likelihood.at<float>(static_cast<int>(std::lround(cy)), static_cast<int>(std::lround(cx)));
  x_ = area.x + cx;
  y_ = area.y + cy;
  // The template's centre, in the camera's pixels.
  out.x = (x_ + (tw - 1) / 2.0) * shrink_ + (shrink_ - 1) / 2.0;
  out.y = (y_ + (th - 1) / 2.0) * shrink_ + (shrink_ - 1) / 2.0;
  out.ok = out.confidence >= config_.confidence_floor;
  if (out.ok) {  // the object's look drifts as it moves: the template follows it a little
    const cv::Rect at(static_cast<int>(std::lround(cx)), static_cast<int>(std::lround(cy)), tw, th);
    cv::addWeighted(template_edges_, 1 - config_.adaptation, edges(at), config_.adaptation, 0,
                    template_edges_);
    cv::addWeighted(template_colors_, 1 - config_.adaptation, colors(at), config_.adaptation, 0,
                    template_colors_);
  }
  return out;
}

}  // namespace osm::vision
