// An output a person keeps (a trace, a report page, a JUnit file, a golden digest, a training
// file, a recording), written so a failed write loses nothing: into a temporary file beside the
// target, renamed over it only once written whole, with the mode the target had. A target
// reached through a symbolic link is written where the link points (the link stays a link). A
// target that is no regular file (a device such as /dev/stdout, a pipe) is written in place.
// Errors (RuntimeError) name the path and what the system said.
#pragma once
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>

#include "engine/base/partial_files.hpp"

namespace osm {

class OutputFile {
 public:
  // RuntimeError naming `path` if it cannot be opened.
  explicit OutputFile(std::string path);
  // Not committed: the temporary file is removed and the target left as it was.
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  std::FILE* get() const { return file_; }
  const std::string& path() const { return path_; }
  // Flushes, closes and renames it over the target; RuntimeError naming the path and the
  // system's reason if any of that (or an earlier write) failed.
  void commit();

 private:
  std::string path_, temp_;  // temp_ empty: written in place
  std::string target_;       // what is replaced: path_, or where its symbolic link points
  std::optional<PartialFile> partial_;  // temp_, removed if a signal ends the process
  std::FILE* file_ = nullptr;
};

// `text` as the whole of `path`, through an OutputFile.
void write_whole(const std::string& path, std::string_view text);

}  // namespace osm
