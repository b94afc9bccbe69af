// `osm run FILE --video OUT.mp4` (and the report's DIR/video.mp4): the camera's view with the
// belief overlay (overlay.hpp), one video frame per camera frame at the camera's rate, as H.264 in
// MP4 ("avc1": Debian's OpenCV writes it through FFmpeg's libx264), which browsers play in a
// <video> element (MPEG-4 part 2, "mp4v", they refuse). OpenCV's writer reports no write error,
// so the video is written to a temporary file, read back whole (every frame written must be in
// it: a full disk leaves a file without its index), and only then copied over the target through
// the whole-file writer (engine/base/output_file.hpp): a failed video is an error, the target left
// as it was, and a signal leaves no temporary file.
#pragma once
#include <opencv2/videoio.hpp>
#include <optional>
#include <string>

#include "engine/base/partial_files.hpp"

namespace osm::report {

class OverlayVideo {
 public:
  OverlayVideo(std::string path, double fps);
  ~OverlayVideo();  // not finished: the temporary file removed, the target left as it was
  OverlayVideo(const OverlayVideo&) = delete;
  OverlayVideo& operator=(const OverlayVideo&) = delete;

  // Appends a frame with its overlay (belief_overlay; RuntimeError if the file cannot be opened
  // for writing).
  void write(const cv::Mat& overlaid);
  int frames() const { return frames_; }
  // Finishes the video and puts it at its path; RuntimeError naming the path if it could not be
  // written whole. No frame written: nothing is.
  void finish();

 private:
  std::string path_, temp_;
  std::optional<PartialFile> removed_on_signal_;  // temp_
  double fps_;
  cv::VideoWriter writer_;
  int frames_ = 0;
};

}  // namespace osm::report
