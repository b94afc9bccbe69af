// The Token Test's items (sim/token_test.hpp): the repository's list holds every part in the
// test's order, each item a scenario on its part's board with the item said after the look; a
// line that is not an item is refused naming the file, the line and what is wrong.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <string>

#include "sim/token_test.hpp"

namespace osm::sim {
namespace {

const std::string kItems = std::string(OSM_SOURCE_DIR) + "/scenarios/token_test/items.txt";

std::string items_file(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

std::string refusal(const std::string& text) {
  const std::string path = items_file("bad_items.txt", text);
  try {
    load_token_test_items(path);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(TokenTestItems, TheListHoldsEveryPartAndEachItemIsAScenarioOnItsPartsBoard) {
  const std::vector<TokenTestItem> items = load_token_test_items(kItems);
  std::map<std::string, int> per_part;
  for (const TokenTestItem& item : items) {
    ++per_part[item.part];
    EXPECT_EQ(item.number, per_part[item.part]) << item.line;
    const Scenario s = token_test_scenario(item, kItems, 7);
    ASSERT_TRUE(s.board.has_value());
    const bool large = item.part == "I" || item.part == "III" || item.part == "V";
    EXPECT_EQ(s.board->tokens, large ? BoardSpec::Tokens::Large : BoardSpec::Tokens::All)
        << item.text;
    ASSERT_FALSE(s.events.empty());
    EXPECT_DOUBLE_EQ(s.events.front().when.at_s, 3.0);
    EXPECT_FALSE(s.expectations.empty()) << item.text;
    EXPECT_GE(s.duration_s, 3.0 + 80.0) << "time for at least two things";
    EXPECT_EQ(s.seed, 7u);
  }
  EXPECT_EQ(per_part["I"], 10);
  EXPECT_EQ(per_part["II"], 10);
  EXPECT_EQ(per_part["III"], 10);
  EXPECT_EQ(per_part["IV"], 10);
  EXPECT_GE(per_part["V"], 21);
}

TEST(TokenTestItems, AnItemOfSeveralUtterancesSaysEachInTurn) {
  const std::string path = items_file(
      "two_utterances.txt",
      "V | Pick up the red circle. / No, the white square. | [{lifted: large_white_square}]\n");
  const std::vector<TokenTestItem> items = load_token_test_items(path);
  ASSERT_EQ(items.size(), 1u);
  const Scenario s = token_test_scenario(items.front(), path, 1);
  ASSERT_EQ(s.events.size(), 2u);
  EXPECT_EQ(s.events[0].text, "Pick up the red circle.");
  EXPECT_EQ(s.events[1].text, "No, the white square.");
  EXPECT_DOUBLE_EQ(s.events[1].when.at_s - s.events[0].when.at_s, 3.0);
}

TEST(TokenTestItems, ALineThatIsNotAnItemIsRefusedNamingTheLine) {
  EXPECT_NE(refusal("# a comment\n\nVI | Touch the red circle. | [{said: okay}]\n")
                .find("bad_items.txt:3: part: 'VI' is none of I, II, III, IV, V"),
            std::string::npos);
  EXPECT_NE(refusal("I | Touch the red circle.\n").find("bad_items.txt:1: an item is 'PART |"),
            std::string::npos);
  EXPECT_NE(refusal("I |  | [{said: okay}]\n").find("bad_items.txt:1: what is said: empty"),
            std::string::npos);
  const std::string rule = refusal("I | Touch the red circle. | [{touched: large_red_circle}]\n");
  EXPECT_NE(rule.find("bad_items.txt:1: rule: "), std::string::npos) << rule;
  EXPECT_NE(rule.find("touched"), std::string::npos) << rule;
  EXPECT_NE(refusal("# nothing\n").find("no items"), std::string::npos);
}

}  // namespace
}  // namespace osm::sim
