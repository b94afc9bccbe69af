// The simulator's include graph: inside sim/ no unit's includes lead back to itself — the judge
// below the runner, the palette below the faces and the renderer.
#include <gtest/gtest.h>

#include "tests/include_graph.hpp"

namespace {

using osm::test::cycle_in;
using osm::test::Graph;

TEST(IncludeGraph, FindsACycle) {
  const Graph g = {{"sim/a", {"sim/b"}}, {"sim/b", {"sim/c"}}, {"sim/c", {"sim/a"}}};
  EXPECT_EQ(cycle_in(g), "sim/a -> sim/b -> sim/c -> sim/a");
  EXPECT_EQ(cycle_in({{"sim/a", {"sim/b"}}, {"sim/b", {}}}), "");
}

TEST(IncludeGraph, TheSimulatorsUnitsHaveNoCycle) {
  const Graph sim = osm::test::units_of("sim");
  ASSERT_TRUE(sim.contains("sim/scenario_run") && sim.contains("sim/judge"));
  EXPECT_TRUE(sim.at("sim/scenario_run").contains("sim/judge")) << "the runner uses the judge";
  EXPECT_EQ(cycle_in(sim), "");
}

}  // namespace
