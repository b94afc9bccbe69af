// Outputs written whole or not at all — see output_file.hpp.
#include "tools/report/output_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace osm::report {
namespace {

std::runtime_error failure(const std::string& what, const std::string& path) {
  return std::runtime_error("cannot " + what + " " + path + ": " + std::strerror(errno));
}

}  // namespace

OutputFile::OutputFile(std::string path) : path_(std::move(path)) {
  std::error_code ec;
  const auto status = std::filesystem::status(path_, ec);
  const bool in_place =
      std::filesystem::exists(status) && !std::filesystem::is_regular_file(status);
  if (!in_place) temp_ = path_ + ".partial-" + std::to_string(::getpid());
  file_ = std::fopen(in_place ? path_.c_str() : temp_.c_str(), "w");
  if (file_ == nullptr) throw failure("write", path_);
}

OutputFile::~OutputFile() {
  if (file_ == nullptr) return;
  std::fclose(file_);
  if (!temp_.empty()) std::remove(temp_.c_str());
}

void OutputFile::commit() {
  std::FILE* f = file_;
  file_ = nullptr;
  const bool written = std::fflush(f) == 0 && std::ferror(f) == 0;
  const int saved = errno;
  const bool closed = std::fclose(f) == 0;
  if (!written || !closed) {
    if (!written) errno = saved;
    const std::runtime_error e = failure("write", path_);
    if (!temp_.empty()) std::remove(temp_.c_str());
    throw e;
  }
  if (!temp_.empty() && std::rename(temp_.c_str(), path_.c_str()) != 0) {
    const std::runtime_error e = failure("replace", path_);
    std::remove(temp_.c_str());
    throw e;
  }
}

void write_whole(const std::string& path, std::string_view text) {
  OutputFile out(path);
  std::fwrite(text.data(), 1, text.size(), out.get());
  out.commit();
}

}  // namespace osm::report
