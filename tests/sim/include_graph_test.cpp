// The include graph of the project's own files (docs/architecture.md, "What exists"): a file and
// its header are one unit, and inside a folder no unit's includes lead back to itself — the
// judge below the runner, the palette below the faces and the renderer. A cycle found is named.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using Graph = std::map<std::string, std::set<std::string>>;

// The units of `folder` (paths without extension, from the source root) and the units of the
// same folder each includes.
Graph units_of(const std::string& folder) {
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
std::string cycle_in(const Graph& g) {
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

TEST(IncludeGraph, FindsACycle) {
  const Graph g = {{"sim/a", {"sim/b"}}, {"sim/b", {"sim/c"}}, {"sim/c", {"sim/a"}}};
  EXPECT_EQ(cycle_in(g), "sim/a -> sim/b -> sim/c -> sim/a");
  EXPECT_EQ(cycle_in({{"sim/a", {"sim/b"}}, {"sim/b", {}}}), "");
}

TEST(IncludeGraph, TheSimulatorsUnitsHaveNoCycle) {
  const Graph sim = units_of("sim");
  ASSERT_TRUE(sim.contains("sim/scenario_run") && sim.contains("sim/judge"));
  EXPECT_TRUE(sim.at("sim/scenario_run").contains("sim/judge")) << "the runner uses the judge";
  EXPECT_EQ(cycle_in(sim), "");
}

}  // namespace
