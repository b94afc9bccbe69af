// What people say to the robot (scenarios/language/corpus.txt, behaviors/language.cpp), scored by
// what it does on random Token Test boards as `osm corpus` gives them (sim/token_test.hpp): a
// sample of the corpus, every kind, each item on boards of seeds of its own; and the behaviours
// that must hold whatever the wording — a pronoun that could be two things asks and does nothing
// until answered, "don't touch X" touches nothing, a yes/no question moves nothing, an unknown
// word is named and leaves a running request running. (The sanitizer build runs a smaller
// sample: tests/scenarios/meson.build.)
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "sim/scenario_run.hpp"
#include "sim/token_test.hpp"
#include "tests/trisk_model.hpp"
#include "tests/trisk_run.hpp"

namespace osm::sim {
namespace {

const std::string kRoot = OSM_SOURCE_DIR;
const std::string kCorpus = kRoot + "/scenarios/language/corpus.txt";

const hal::RobotModel& model() { return test::trisk_model(); }

RunOptions with_behaviors() { return test::trisk_run_options(); }

std::string told(const RunReport& r) {
  std::string all;
  for (const ExpectationResult& e : r.results) {
    if (!e.met) all += "\n  not met: " + e.expectation->text + " (" + e.observed + ")";
  }
  for (const std::string& u : r.said) all += "\n  said \"" + u + "\"";
  return all;
}

// A corpus item said on the board of `seed`; its rule met.
void expect_passes(const TokenTestItem& item, std::uint32_t seed) {
  const Scenario s = token_test_scenario(item, kCorpus, seed);  // the report points into it
  const RunReport r = run_scenario(s, model(), with_behaviors());
  EXPECT_TRUE(r.all_met()) << item.part << " (line " << item.line << ") \"" << item.text
                           << "\" on board " << seed << told(r);
}

// One item of every kind of the corpus (the `n`th of its kind, wrapping), each on a board of its
// own.
std::vector<TokenTestItem> one_of_each_kind(std::size_t n) {
  std::map<std::string, std::vector<TokenTestItem>> kinds;
  for (const TokenTestItem& item : load_corpus_items(kCorpus)) kinds[item.part].push_back(item);
  std::vector<TokenTestItem> out;
  for (const auto& [kind, items] : kinds) out.push_back(items[n % items.size()]);
  return out;
}

class EveryKind : public ::testing::TestWithParam<int> {};

TEST_P(EveryKind, IsDoneOnARandomBoard) {
  const auto n = static_cast<std::size_t>(GetParam());
  for (const TokenTestItem& item : one_of_each_kind(3 * n + 1)) {
    expect_passes(item, 7000 + static_cast<std::uint32_t>(100 * n + item.line));
  }
}
// A sample (the sweep over every item and seeds is `osm corpus`, a benchmark command, not a test).
INSTANTIATE_TEST_SUITE_P(Sample, EveryKind, ::testing::Values(0));

TokenTestItem said(const std::string& text, const std::string& rule,
                   const std::string& board = "tokens: large") {
  TokenTestItem item{"test", text, rule, 1, 1};
  item.board = board;
  item.hold = true;
  return item;
}

// "It" after two things were named is either: the robot asks which, and does nothing till told.
TEST(Language, APronounWithTwoCandidatesAsksAndWaitsForTheAnswer) {
  expect_passes(
      said("touch the green square and the white circle // pick it up",
           "[{said: \"^which one do you mean: the green square or the white circle\\\\?$\"}, "
           "{never: {lifted: large_green_square}}, {never: {lifted: large_white_circle}}]"),
      81);
  expect_passes(said("touch the green square and the white circle // pick it up // the white one",
                     "[{lifted: large_white_circle}, {never: {lifted: large_green_square}}]"),
                82);
}

// "Pick up the red one" (a square and a circle are red) … "the circle": the phrase alone
// completes the one that picked out no one object, said while the robot still looks and after it
// said which ones it could be.
TEST(Language, APhraseAloneCompletesOneThatPickedOutNoOneObject) {
  expect_passes(said("pick up the red one // the circle",
                     "[{lifted: large_red_circle}, {never: {lifted: large_red_square}}]"),
                87);
  expect_passes(
      said("touch the green one // the square", "[{touched: [large_green_square], only: true}]"),
      88);
}

TEST(Language, DontTouchTouchesNothing) {
  for (const char* text : {"Don't touch the red circle.", "please do not touch the blue square",
                           "never touch the yellow circle"}) {
    expect_passes(said(text, "[{still: true}, {said: \"^okay, I won't touch the \"}]"), 83);
  }
}

TEST(Language, AYesNoQuestionMovesNothing) {
  expect_passes(
      said("Is there a black square?", "[{still: true}, {said: \"^no, I see no black square$\"}]"),
      84);
  expect_passes(said("are there any green circles?", "[{still: true}, {said: \"^yes\"}]"), 85);
  expect_passes(said("can you lift the white square?",
                     "[{still: true}, {said: \"^yes, I think so: I can reach it, though I "
                     "haven't tried yet$\"}]"),
                86);
}

// A placement is not done before the hand has moved the object: on this corpus item's board
// (`osm corpus --seed 1`) the square to be put on the other, followed by mean shift while the neck
// turned to answer, was once believed 8 cm nearer — on the place it was to go — and the request
// ended "done" with nothing touched (the box's motion in the image was the camera's).
TEST(Language, APlacementIsDoneByTheHandNotByTheNeckTurning) {
  for (const TokenTestItem& item : load_corpus_items(kCorpus)) {
    if (item.text != "stack the squares: the yellow one and the red one") continue;
    expect_passes(item, 1000 + static_cast<std::uint32_t>(item.line));  // osm corpus --seed 1
    return;
  }
  FAIL() << "the corpus item is gone";
}

// "Now put it back" after the robot moved a token it no longer holds: back where it rested when
// the hand last lifted or pushed it (its `moved_from`), not 5 cm away from the robot ("move it
// back" of a token never moved). After a hand-me, it was 40–50 cm from there, in front of the
// person. "Now turn it back": the turn before, the other way (once it was a second turn the same
// way, a square left a quarter turn round).
TEST(Language, PutItBackReturnsATokenToWhereItWasLifted) {
  expect_passes(said("hand me the green square // thanks, now put it back",
                     "[{lifted: large_green_square}, {on_table: large_green_square}, "
                     "{moved: large_green_square, max: 0.03}]"),
                89);
  expect_passes(said("put the red circle to the left of the blue square // put it back",
                     "[{lifted: large_red_circle}, {moved: large_red_circle, max: 0.03}]"),
                90);
  expect_passes(said("slide the yellow circle right 10 cm // and now put it back",
                     "[{moved: large_yellow_circle, max: 0.03}]"),
                94);
  expect_passes(said("slide the red circle 6 cm to the right // now slide it back where it was",
                     "[{moved: large_red_circle, max: 0.025}]"),
                97);
  expect_passes(said("rotate the white square // now turn it back",
                     "[{touched: [large_white_square], only: true}, "
                     "{turned: large_white_square, min: -15, max: 15}]"),
                95);
}

// What is asked while the robot acts on an earlier request is done after it (once both ran at
// once, and the second lost the arm: "I can't do that: something else needed my arm").
TEST(Language, WhatIsAskedWhileTheRobotActsIsDoneAfter) {
  expect_passes(said("touch the green square / and the red one too",
                     "[{touched: [large_green_square, large_red_square], only: true, "
                     "in_order: true}, {never: {said: \"(?i)can't\"}}]"),
                96);
}

// A question's phrases are said too: "the blue one" after "how many squares are there?" is the
// blue square (once it was the blue square or the blue circle: "which one do you mean?").
TEST(Language, OneAfterAQuestionTakesTheKindAskedAbout) {
  expect_passes(said("how many squares are there? // touch the blue one",
                     "[{touched: [large_blue_square], only: true}]"),
                98);
}

// "The small one" with no kind of its own is of the kind said last; "group them" puts the two
// just said together (both once read as "one thing" or every object on the board); "beside it"
// is beside what was just said (once a reference to anything on the board: "which one?").
TEST(Language, OneAndThemTakeWhatWasSaidBefore) {
  expect_passes(said("pick up the large blue circle // put it beside the small one",
                     "[{distance: [large_blue_circle, small_blue_circle], max: 0.13}, "
                     "{moved: small_blue_circle, max: 0.03}]",
                     "tokens: all"),
                91);
  expect_passes(said("touch the red square and the green circle // group them",
                     "[{distance: [large_red_square, large_green_circle], max: 0.13}, "
                     "{lifted: [large_red_square, large_green_circle], exactly: 1}]"),
                92);
  expect_passes(said("give me the bigger red square // now put the small red square beside it",
                     "[{lifted: large_red_square}, {lifted: small_red_square}, "
                     "{distance: [small_red_square, large_red_square], max: 0.14}]",
                     "tokens: all"),
                93);
}

// An unknown word said while the hand reaches is named; the touch goes on to the end.
TEST(Language, AnUnknownWordLeavesARunningRequestRunning) {
  expect_passes(
      said("Touch the blue square. / Frobnicate the red circle.",
           "[{touched: [large_blue_square], only: true}, "
           "{said: \"^I know \\\"the red circle\\\" but not the word \\\"frobnicate\\\"$\"}, "
           "{never: {said: \"can't\"}}]"),
      87);
}

}  // namespace
}  // namespace osm::sim
