// The include graph of the project's own files (docs/architecture.md, "What exists"): the units
// of a folder (a file and its header one unit) or the subfolders of a folder, what each includes of
// the others, and a cycle among them named. The sim and engine suites check their folders with it.
#pragma once
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace osm::test {

namespace fs = std::filesystem;
using Graph = std::map<std::string, std::set<std::string>>;

// The units of `folder` (paths without extension, from the source root) and the units of the
// same folder each includes.
inline Graph units_of(const std::string& folder) {
  Graph g;
  const std::regex include("#include \"(" + folder + "/[^\"/]+)\\.hpp\"");
  for (const fs::directory_entry& e : fs::directory_iterator(fs::path(OSM_SOURCE_DIR) / folder)) {
    const std::string ext = e.path().extension();
    if (ext != ".hpp" && ext != ".cpp") continue;
    const std::string unit = folder + "/" + e.path().stem().string();
    g[unit];
    std::ifstream in(e.path());
    for (std::string line; std::getline(in, line);) {
      std::smatch m;
      if (std::regex_search(line, m, include) && m[1] != unit) g[unit].insert(m[1]);
    }
  }
  return g;
}

// A cycle of `g` ("a -> b -> a"), or "" if there is none.
inline std::string cycle_in(const Graph& g) {
  std::map<std::string, int> state;  // 1 on the path, 2 done
  std::vector<std::string> path;
  std::string found;
  const auto visit = [&](const auto& self, const std::string& u) -> void {
    state[u] = 1;
    path.push_back(u);
    const auto edges = g.find(u);
    for (const std::string& v : edges == g.end() ? std::set<std::string>{} : edges->second) {
      if (!found.empty()) break;
      if (state[v] == 1) {
        for (auto at = std::find(path.begin(), path.end(), v); at != path.end(); ++at) {
          found += *at + " -> ";
        }
        found += v;
      } else if (state[v] == 0) {
        self(self, v);
      }
    }
    path.pop_back();
    state[u] = 2;
  };
  for (const auto& [u, edges] : g) {
    if (state[u] == 0 && found.empty()) visit(visit, u);
  }
  return found;
}

// The subfolders of `folder` ("engine/core", …) and the other subfolders each one's files include.
inline Graph subfolders_of(const std::string& folder) {
  Graph g;
  const std::regex include("#include \"(" + folder + "/[^\"/]+)/[^\"]+\"");
  for (const fs::directory_entry& dir : fs::directory_iterator(fs::path(OSM_SOURCE_DIR) / folder)) {
    if (!dir.is_directory()) continue;
    const std::string sub = folder + "/" + dir.path().filename().string();
    g[sub];
    for (const fs::directory_entry& e : fs::directory_iterator(dir.path())) {
      std::ifstream in(e.path());
      for (std::string line; std::getline(in, line);) {
        std::smatch m;
        if (std::regex_search(line, m, include) && m[1] != sub) g[sub].insert(m[1]);
      }
    }
  }
  return g;
}

}  // namespace osm::test
