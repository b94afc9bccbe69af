// The overlay video — see video.hpp.
#include "tools/report/video.hpp"

#include <stdexcept>

#include "engine/base/errors.hpp"

namespace osm::report {

void OverlayVideo::write(const cv::Mat& img) {
  if (!writer_.isOpened() &&
      !writer_.open(path_, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('a', 'v', 'c', '1'), fps_,
                    img.size())) {
    throw RuntimeError("cannot write the video " + path_ +
                       " (OpenCV's VideoWriter through FFmpeg, H.264)");
  }
  writer_.write(img);
  ++frames_;
}

}  // namespace osm::report
