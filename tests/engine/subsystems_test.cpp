// The engine's subsystems (engine/meson.build, docs/architecture.md "The engine's subsystems"):
// what each folder's files include of the other folders is what its library declares, so the
// subsystems form no cycle and the language library (all hal/speech links) needs only the base.
#include <gtest/gtest.h>

#include "tests/include_graph.hpp"

namespace {

using osm::test::Graph;

TEST(Subsystems, IncludeOnlyTheSubsystemsTheyAreBuiltOn) {
  const Graph g = osm::test::subfolders_of("engine");
  const Graph declared = {
      {"engine/base", {}},
      {"engine/trace", {"engine/base"}},
      {"engine/belief", {"engine/base"}},
      {"engine/language", {"engine/base"}},
      {"engine/core", {"engine/base", "engine/belief", "engine/trace"}},
      {"engine/planning", {"engine/base", "engine/belief", "engine/core", "engine/trace"}},
  };
  ASSERT_EQ(g.size(), declared.size()) << "a subsystem was added or removed: declare it here";
  for (const auto& [sub, includes] : g) {
    ASSERT_TRUE(declared.contains(sub)) << sub;
    for (const std::string& used : includes) {
      EXPECT_TRUE(declared.at(sub).contains(used)) << sub << " includes " << used;
    }
  }
  EXPECT_EQ(osm::test::cycle_in(g), "");
}

TEST(Subsystems, TheScanSeesWhatTheFilesInclude) {
  const Graph g = osm::test::subfolders_of("engine");
  ASSERT_TRUE(g.contains("engine/core"));
  EXPECT_TRUE(g.at("engine/core").contains("engine/belief"))
      << "the engine owns the belief context";
  EXPECT_FALSE(g.at("engine/language").contains("engine/core"));
}

}  // namespace
