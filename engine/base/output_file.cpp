// Outputs written whole or not at all — see output_file.hpp.
#include "engine/base/output_file.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "engine/base/errors.hpp"

namespace osm {
namespace {

RuntimeError failure(const std::string& what, const std::string& path) {
  return RuntimeError("cannot " + what + " " + path + ": " + std::strerror(errno));
}

}  // namespace

OutputFile::OutputFile(std::string path) : path_(std::move(path)), target_(path_) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto status = fs::status(path_, ec);
  const bool in_place = fs::exists(status) && !fs::is_regular_file(status);
  if (fs::is_symlink(fs::symlink_status(path_, ec))) {
    const fs::path resolved = fs::canonical(path_, ec);
    if (!ec) target_ = resolved.string();
  }
  if (!in_place) {
    temp_ = target_ + ".partial-" + std::to_string(::getpid());
    partial_.emplace(temp_);
  }
  file_ = std::fopen(in_place ? path_.c_str() : temp_.c_str(), "w");
  if (file_ == nullptr) throw failure("write", path_);
  struct stat st {};
  if (!in_place && ::stat(target_.c_str(), &st) == 0) ::fchmod(::fileno(file_), st.st_mode & 07777);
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
    const RuntimeError e = failure("write", path_);
    if (!temp_.empty()) std::remove(temp_.c_str());
    throw e;
  }
  if (!temp_.empty() && std::rename(temp_.c_str(), target_.c_str()) != 0) {
    const RuntimeError e = failure("replace", path_);
    std::remove(temp_.c_str());
    throw e;
  }
}

void write_whole(const std::string& path, std::string_view text) {
  OutputFile out(path);
  std::fwrite(text.data(), 1, text.size(), out.get());
  out.commit();
}

}  // namespace osm
