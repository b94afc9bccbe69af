// `osm run FILE --video OUT.mp4` (and the report's DIR/video.mp4): the camera's view with the
// belief overlay (overlay.hpp), one video frame per camera frame at the camera's rate, as H.264 in
// MP4 ("avc1": Debian's OpenCV writes it through FFmpeg's libx264), which browsers play in a
// <video> element (MPEG-4 part 2, "mp4v", they refuse).
#pragma once
#include <opencv2/videoio.hpp>
#include <string>

namespace osm::report {

class OverlayVideo {
 public:
  OverlayVideo(std::string path, double fps) : path_(std::move(path)), fps_(fps) {}
  // Appends a frame with its overlay (belief_overlay; std::runtime_error if the file cannot be
  // opened for writing).
  void write(const cv::Mat& overlaid);
  int frames() const { return frames_; }
  // Finishes the file (also done when it is destroyed).
  void close() { writer_.release(); }

 private:
  std::string path_;
  double fps_;
  cv::VideoWriter writer_;
  int frames_ = 0;
};

}  // namespace osm::report
