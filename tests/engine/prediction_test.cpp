// thesis §3.4.4 prediction (engine/planning/prediction.hpp), including the thesis's worked example.
#include <gtest/gtest.h>

#include <vector>

#include "engine/planning/prediction.hpp"

namespace osm {
namespace {

void add_all(OutcomeStatistics& s, OutcomeKey key, int failures, std::vector<double> times) {
  for (int i = 0; i < failures; ++i) s.add(key, false, 50.0);
  for (double t : times) s.add(key, true, t);
}

// MoveObjectTo(object = Obj1, location = Loc2); Obj1 is red and square, Loc2 out of reach.
TEST(Prediction, ThesisWorkedExample) {
  OutcomeStatistics s;  // tau = 300 s
  const std::string_view cls = "MoveObjectTo";
  // 40 % likelihood for red, with times all over the place.
  add_all(s, {cls, "object", "color", "red"}, 6, {5, 120, 300, 20});
  // 2 % likelihood for out_of_reach; its one success says nothing about time.
  add_all(s, {cls, "location", "out_of_reach", "true"}, 49, {400});
  // 80 % and consistently about 30 s for Obj1 itself.
  add_all(s, {cls, "object", "id", "Obj1"}, 2, {29, 30, 31, 30, 30, 29, 31, 30});
  // The baseline: half the attempts succeeded, at widely varying times.
  std::vector<double> spread;
  for (int i = 0; i < 50; ++i) spread.push_back(5.0 + 10.0 * i);
  add_all(s, {cls, {}, {}, {}}, 50, spread);
  const std::vector<OutcomeKey> lookups = {
      {cls, "object", "color", "red"},           {cls, "object", "shape", "square"},
      {cls, "location", "out_of_reach", "true"}, {cls, "object", "id", "Obj1"},
      {cls, "location", "id", "Loc2"},
  };
  EXPECT_EQ(s.find({cls, "object", "shape", "square"}), nullptr) << "never seen: no data";
  const Prediction p = s.predict(cls, lookups);
  EXPECT_DOUBLE_EQ(p.likelihood, 0.02);
  EXPECT_NEAR(p.outcome_time_s, 30.0, 0.01);
  EXPECT_NEAR(p.success_rate_s, 1500.0, 1.0);
  EXPECT_NEAR(p.k, 1.0 / 6.0, 1e-3);
  EXPECT_NEAR(p.k, 0.167, 5e-4);
}

TEST(Prediction, RareTuplesBackOffTowardsTheBaseline) {
  OutcomeStatistics s(PredictionConfig{.backoff_count = 5});
  const std::string_view cls = "Grasp";
  add_all(s, {cls, {}, {}, {}}, 2, {3, 3, 3, 3, 3, 3, 3, 3});  // 80 %
  add_all(s, {cls, "object", "color", "blue"}, 1, {});         // one failure
  const OutcomeKey blue{cls, "object", "color", "blue"};
  const Prediction p = s.predict(cls, {&blue, 1});
  // One failure seen, four more "virtual" trials at the baseline's 80 %.
  EXPECT_DOUBLE_EQ(p.likelihood, (0 + 4 * 0.8) / 5);
}

TEST(Prediction, NoDataAtAllUsesThePriorAndTheDefaultTime) {
  OutcomeStatistics s;
  const Prediction p = s.predict("Unknown", {});
  EXPECT_DOUBLE_EQ(p.likelihood, s.config().prior_likelihood);
  EXPECT_DOUBLE_EQ(p.outcome_time_s, s.config().default_outcome_time_s);
  EXPECT_DOUBLE_EQ(p.k, 1.0 / (1.0 + (10.0 / 0.5) / 300.0));
}

TEST(Prediction, AnAttributeThatAlwaysFailsDrivesKDown) {
  OutcomeStatistics s;
  const std::string_view cls = "Lift";
  add_all(s, {cls, {}, {}, {}}, 0, {2, 2, 2, 2, 2, 2});
  add_all(s, {cls, "object", "weight", "heavy"}, 6, {});
  const OutcomeKey light{cls, "object", "weight", "light"};
  const OutcomeKey heavy{cls, "object", "weight", "heavy"};
  EXPECT_GT(s.predict(cls, {&light, 1}).k, 0.9);
  EXPECT_EQ(s.predict(cls, {&heavy, 1}).k, 0.0);
}

}  // namespace
}  // namespace osm
