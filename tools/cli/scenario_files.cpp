// The scenario files below a folder — see scenario_files.hpp.
#include "tools/cli/scenario_files.hpp"

#include <dirent.h>
#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <set>
#include <utility>

#include "engine/base/input_file.hpp"

namespace osm::cli {

ScenarioFiles scenario_files_below(const std::string& dir) {
  ScenarioFiles out;
  std::set<std::pair<dev_t, ino_t>> visited;  // the folders entered, by device and inode
  std::vector<std::string> pending = {dir};
  while (!pending.empty()) {
    const std::string folder = std::move(pending.back());
    pending.pop_back();
    struct stat st {};
    if (::stat(folder.c_str(), &st) != 0) {
      out.skipped.push_back(folder + ": " + std::strerror(errno));
      continue;
    }
    if (!visited.insert({st.st_dev, st.st_ino}).second) continue;  // entered already
    DIR* d = ::opendir(folder.c_str());
    if (d == nullptr) {
      out.skipped.push_back(folder + ": cannot open the folder: " + std::strerror(errno));
      continue;
    }
    const std::string prefix = folder.ends_with('/') ? folder : folder + "/";
    while (const dirent* e = ::readdir(d)) {
      const std::string name = e->d_name;
      if (name == "." || name == "..") continue;
      const std::string path = prefix + name;
      const bool scenario = name.ends_with(".yaml");
      struct stat entry {};
      if (::stat(path.c_str(), &entry) != 0) {
        if (scenario) out.skipped.push_back(path + ": " + std::strerror(errno));
        continue;
      }
      if (S_ISDIR(entry.st_mode)) {
        pending.push_back(path);
      } else if (scenario && S_ISREG(entry.st_mode)) {
        out.files.push_back(path);
      } else if (scenario) {
        out.skipped.push_back(path + ": " + file_kind(entry.st_mode) + ", not a regular file");
      } else if (name.ends_with(".yml") && S_ISREG(entry.st_mode)) {
        out.skipped.push_back(path + ": scenarios are named *.yaml");  // a slip worth a word
      }
    }
    ::closedir(d);
  }
  std::sort(out.files.begin(), out.files.end());
  std::sort(out.skipped.begin(), out.skipped.end());
  return out;
}

}  // namespace osm::cli
