// Failures as values (engine/core/failure.hpp): a chain of causes, worded in one place, and the
// innermost one found by following the values, not by reading the words back.
#include <gtest/gtest.h>

#include "engine/core/failure.hpp"
#include "engine/core/outcome.hpp"

namespace osm {
namespace {

TEST(Failure, AChainIsWordedFromTheOutsideIn) {
  const Failure slipped = Failure::said("it slipped out of the hand", 7);
  const Failure step = Failure::step(2, Failure::child_failed("LiftUp", slipped));
  EXPECT_EQ(words(step), "step 2: LiftUp failed: it slipped out of the hand");
  EXPECT_EQ(&innermost(step), step.cause->cause.get());
  EXPECT_EQ(innermost(step).code, 7);
  const Failure plan =
      Failure::no_plan("HeldAt", std::make_shared<const Failure>(Failure::child_failed(
                                     "Grasp", Failure::lost_resource("hand"))));
  EXPECT_EQ(words(plan), "no plan for HeldAt; the last try: Grasp failed: lost resource hand");
  EXPECT_EQ(innermost(plan).kind, Failure::Kind::LostResource);
  EXPECT_EQ(innermost(plan).text, "hand");
  const Failure alone = Failure::no_plan("Levitating", nullptr);
  EXPECT_EQ(words(alone), "no plan for Levitating");
  EXPECT_EQ(&innermost(alone), &alone);
  EXPECT_EQ(words(Failure::exception("bad")), "exception: bad");
  EXPECT_EQ(words(Failure::child_vanished(12)), "child 12 vanished");
}

TEST(Failure, AnOutcomeKeepsItsFailureAndItsWords) {
  const Outcome o = Outcome::failure(Failure::reply("I can't find the red circle"));
  EXPECT_FALSE(o.ok());
  EXPECT_EQ(o.why().kind, Failure::Kind::Reply);
  EXPECT_EQ(o.reason(), "I can't find the red circle");
  const Outcome said = Outcome::failure("the hand does not hold it");
  EXPECT_EQ(said.why().kind, Failure::Kind::Said);
  EXPECT_EQ(said.reason(), "the hand does not hold it");
  const Outcome ok = Outcome::success(1.0);
  EXPECT_TRUE(ok.ok());
  EXPECT_EQ(ok.reason(), "");
  EXPECT_EQ(ok.why().kind, Failure::Kind::Said);
  EXPECT_EQ(ok.why().text, "");
}

}  // namespace
}  // namespace osm
