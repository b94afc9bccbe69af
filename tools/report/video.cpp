// The overlay video — see video.hpp.
#include "tools/report/video.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "engine/base/errors.hpp"
#include "engine/base/output_file.hpp"

namespace osm::report {

OverlayVideo::OverlayVideo(std::string path, double fps)
    : path_(std::move(path)),
      temp_((std::filesystem::temp_directory_path() /
             ("osm-video-" + std::to_string(::getpid()) + "-" +
              std::to_string(reinterpret_cast<std::uintptr_t>(this)) + ".mp4"))
                .string()),
      fps_(fps) {}

OverlayVideo::~OverlayVideo() {
  writer_.release();
  std::remove(temp_.c_str());
}

void OverlayVideo::write(const cv::Mat& img) {
  if (!writer_.isOpened()) {
    removed_on_signal_.emplace(temp_);
    if (!writer_.open(temp_, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('a', 'v', 'c', '1'), fps_,
                      img.size())) {
      throw RuntimeError("cannot write the video " + path_ +
                         " (OpenCV's VideoWriter through FFmpeg, H.264)");
    }
  }
  writer_.write(img);
  ++frames_;
}

void OverlayVideo::finish() {
  if (frames_ == 0) return;
  writer_.release();
  cv::VideoCapture back(temp_, cv::CAP_FFMPEG);
  const double read = back.isOpened() ? back.get(cv::CAP_PROP_FRAME_COUNT) : 0;
  back.release();
  if (read != frames_) {
    throw RuntimeError("writing the video " + path_ +
                       " failed: " + std::to_string(static_cast<long long>(read)) + " of " +
                       std::to_string(frames_) + " frames could be read back (a full disk?)");
  }
  OutputFile out(path_);
  std::FILE* in = std::fopen(temp_.c_str(), "rb");
  if (in == nullptr) throw RuntimeError("cannot read back the video written for " + path_);
  char chunk[1 << 16];
  bool ok = true;
  for (std::size_t n; ok && (n = std::fread(chunk, 1, sizeof chunk, in)) > 0;) {
    ok = std::fwrite(chunk, 1, n, out.get()) == n;
  }
  ok = ok && std::ferror(in) == 0;
  const int error = errno;
  std::fclose(in);
  if (!ok) throw RuntimeError("cannot write the video " + path_ + ": " + std::strerror(error));
  out.commit();
  std::remove(temp_.c_str());
}

}  // namespace osm::report
