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

// A stack stands in its bottom token's cell, each token on the one below it; the cells of the
// others are left empty, and the rest of the board is as the seed lays it out without stacks.
TEST(Board, AStackStandsInItsBottomTokensCell) {
  const Scenario s = parse_scenario(
      "duration: 5\nscene:\n  board: {tokens: large, stacks: [[large_blue_square, "
      "large_red_square, large_white_circle]]}\n",
      "stacks.yaml");
  ASSERT_TRUE(s.board);
  ASSERT_EQ(s.board->stacks.size(), 1u);
  const std::vector<ObjectSpec> flat = lay_out_board({.tokens = BoardSpec::Tokens::Large}, 5);
  const std::vector<ObjectSpec> piled = scene_objects(s, 5);
  ASSERT_EQ(piled.size(), flat.size());
  const auto find = [](const std::vector<ObjectSpec>& in, const std::string& id) {
    return *std::find_if(in.begin(), in.end(), [&](const ObjectSpec& o) { return o.id == id; });
  };
  const ObjectSpec blue = find(piled, "large_blue_square"), red = find(piled, "large_red_square"),
                   white = find(piled, "large_white_circle");
  EXPECT_EQ(blue.at, find(flat, "large_blue_square").at);
  EXPECT_EQ(blue.bottom, 0.0);
  EXPECT_EQ(red.at, blue.at);
  EXPECT_NEAR(red.bottom, 0.05, 0.001);
  EXPECT_EQ(white.at, blue.at);
  EXPECT_NEAR(white.bottom, 0.10, 0.001);
  EXPECT_EQ(red.yaw, find(flat, "large_red_square").yaw) << "each keeps its own turn";
  for (const ObjectSpec& o : piled) {
    if (o.id != "large_red_square" && o.id != "large_white_circle") {
      EXPECT_EQ(o.at, find(flat, o.id).at) << o.id;
    }
  }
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
  EXPECT_EQ(error("{tokens: large, stacks: [[large_red_square, small_red_square]]}"),
            "bad.yaml:3: field 'stacks': 'small_red_square' is not a token of this board (the 10 "
            "large ones)");
  EXPECT_EQ(error("{stacks: [[large_red_square, large_blue_square], [large_red_square, "
                  "small_red_square]]}"),
            "bad.yaml:3: field 'stacks': 'large_red_square' is piled twice");
  EXPECT_EQ(error("{stacks: [[large_red_square]]}"),
            "bad.yaml:3: field 'stacks': each stack is a list of at least two token ids, bottom "
            "first");
  EXPECT_EQ(error("{stacks: large_red_square}"), "bad.yaml:3: field 'stacks': expected a list");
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
