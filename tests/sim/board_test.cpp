// sim/board: the Token Test's board laid out from a seed — every token once, on a grid with the
// gap asked for, shuffled and turned by the seed; a scenario's `scene: {board: …}` and its errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "sim/board.hpp"
#include "sim/scenario.hpp"

namespace osm::sim {
namespace {

std::set<std::string> ids(const std::vector<ObjectSpec>& objects) {
  std::set<std::string> out;
  for (const ObjectSpec& o : objects) out.insert(o.id);
  return out;
}

TEST(Board, AllTwentyTokensStandOnAGridWithTheGapAsked) {
  const BoardSpec spec{.tokens = BoardSpec::Tokens::All, .gap = 0.03, .at = {0.5, 0.02}};
  const std::vector<ObjectSpec> board = lay_out_board(spec, 7);
  ASSERT_EQ(board.size(), 20u);
  std::set<std::string> expected;
  for (const TokenKind& k : board_tokens(BoardSpec::Tokens::All)) expected.insert(k.id());
  EXPECT_EQ(ids(board), expected);
  EXPECT_TRUE(expected.contains("large_red_square") && expected.contains("small_white_circle"));
  // Nearest neighbours one cell apart: 6 cm (the largest circle) and the gap.
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (const ObjectSpec& o : board) {
    double nearest = 1e9;
    for (const ObjectSpec& p : board) {
      if (&o != &p) nearest = std::min(nearest, (o.at - p.at).norm());
    }
    EXPECT_NEAR(nearest, 0.09, 1e-9) << o.id;
    sum += o.at;
  }
  EXPECT_LT((sum / 20 - spec.at).norm(), 1e-9) << "centred where asked";
  // Tokens at the robot's scale: 5 and 3 cm cubes, discs 6 and 3.6 cm across.
  const ObjectSpec large_circle = token_object(*token_of("large_blue_circle"));
  EXPECT_EQ(large_circle.shape, Shape::Cylinder);
  EXPECT_DOUBLE_EQ(large_circle.size.x(), 0.03);
  EXPECT_DOUBLE_EQ(token_object(*token_of("small_green_square")).size.z(), 0.03);
  EXPECT_FALSE(token_of("large_purple_square"));
}

TEST(Board, TheLargeBoardHoldsTheTenLargeTokens) {
  const std::vector<ObjectSpec> board = lay_out_board({.tokens = BoardSpec::Tokens::Large}, 3);
  ASSERT_EQ(board.size(), 10u);
  for (const ObjectSpec& o : board) EXPECT_TRUE(o.id.starts_with("large_")) << o.id;
}

TEST(Board, TheSeedShufflesTheTokensAndTurnsTheSquares) {
  const BoardSpec spec;
  const std::vector<ObjectSpec> a = lay_out_board(spec, 11), again = lay_out_board(spec, 11);
  const std::vector<ObjectSpec> b = lay_out_board(spec, 12);
  int moved = 0;
  std::set<double> yaws;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].id, again[i].id);
    EXPECT_EQ(a[i].at, again[i].at);
    EXPECT_EQ(a[i].yaw, again[i].yaw);
    moved += a[i].id != b[i].id;
    if (a[i].shape == Shape::Box) {
      EXPECT_GE(a[i].yaw, -M_PI / 4);
      EXPECT_LT(a[i].yaw, M_PI / 4);
      yaws.insert(a[i].yaw);
    } else {
      EXPECT_EQ(a[i].yaw, 0.0);
    }
  }
  EXPECT_GT(moved, 10) << "another seed, another board";
  EXPECT_EQ(yaws.size(), 10u) << "every square at a yaw of its own";
}

TEST(Board, AScenarioAsksForABoardAndItsTokensAreKnownByName) {
  const Scenario s = parse_scenario(
      "duration: 5\n"
      "scene:\n"
      "  board: {tokens: large, gap: 0.04, at: [0.45, -0.05]}\n"
      "  objects:\n"
      "    - {id: cup, shape: cylinder, radius: 0.03, length: 0.08, at: [0.3, 0.3]}\n"
      "expect:\n"
      "  - {touched: [large_red_circle]}\n",
      "board.yaml");
  ASSERT_TRUE(s.board);
  EXPECT_EQ(s.board->tokens, BoardSpec::Tokens::Large);
  EXPECT_DOUBLE_EQ(s.board->gap, 0.04);
  const std::vector<ObjectSpec> scene = scene_objects(s, 9);
  ASSERT_EQ(scene.size(), 11u);
  EXPECT_EQ(scene.front().id, "cup");
  EXPECT_EQ(ids(scene), ids(scene_objects(s, 9)));
  std::vector<std::string> order9, order10;
  for (const ObjectSpec& o : scene_objects(s, 9)) order9.push_back(o.id);
  for (const ObjectSpec& o : scene_objects(s, 10)) order10.push_back(o.id);
  EXPECT_NE(order9, order10) << "laid out from the run's seed";
}

TEST(Board, ABadBoardIsRefusedWithItsLineAndField) {
  const auto error = [](const std::string& board) {
    try {
      parse_scenario("duration: 5\nscene:\n  board: " + board + "\n", "bad.yaml");
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(error("{tokens: some}"),
            "bad.yaml:3: field 'tokens': expected all (20 tokens) or large (the 10 large ones)");
  EXPECT_EQ(error("{gap: -0.01}"), "bad.yaml:3: field 'gap': must be from 0 to 0.1 m, not -0.01");
  EXPECT_EQ(error("{gap: .nan}"), "bad.yaml:3: field 'gap': expected a finite number, not '.nan'");
  EXPECT_NE(error("{at: [2, 0]}").find("field 'at': the board's centre must be on the table"),
            std::string::npos);
  EXPECT_NE(error("{colour: red}").find("field 'colour': unknown field in board"),
            std::string::npos);
  const std::string clash = [] {
    try {
      parse_scenario(
          "duration: 5\nscene:\n  objects:\n    - {id: large_red_square, shape: box, size: "
          "[0.05, 0.05, 0.05], at: [0.3, 0.3]}\n  board: {tokens: all}\n",
          "clash.yaml");
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  }();
  EXPECT_NE(clash.find("the board's token 'large_red_square' is also an object of the scene"),
            std::string::npos)
      << clash;
}

}  // namespace
}  // namespace osm::sim
