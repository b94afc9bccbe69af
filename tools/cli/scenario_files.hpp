// The scenario files below a folder, for `osm run DIR` and `osm golden`: the folder tree walked
// once — every folder entered at most once, however symbolic links lead back to it, so a link to
// a parent never loops — taking the regular files named *.yaml (a link to one too), sorted. What
// it could not enter or would not take (an unreadable folder, a *.yaml that is a folder, FIFO or
// device, a dangling link) is listed with the reason, for the caller to say.
#pragma once
#include <string>
#include <vector>

namespace osm::cli {

struct ScenarioFiles {
  std::vector<std::string> files;
  std::vector<std::string> skipped;  // "PATH: why"
};

ScenarioFiles scenario_files_below(const std::string& dir);

}  // namespace osm::cli
