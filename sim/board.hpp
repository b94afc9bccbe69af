// thesis §5.2: the Token Test's board as a scenario gives it — the standard set of tokens (large
// and small squares and circles in red, yellow, green, blue and white; at the robot's scale,
// cubes and flat-topped cylinders) laid out at random from the run's seed: a grid of cells with
// `gap` between neighbouring large circles, the tokens shuffled over the cells, each square at a
// random yaw, some of them piled up if asked. The ids are the tokens' names (`large_red_square`,
// `small_white_circle`, …), so a scenario's events and expectations name them whatever the
// layout.
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/scene.hpp"

namespace osm::sim {

struct BoardSpec {
  enum class Tokens { All, Large } tokens = Tokens::All;  // all 20, or only the 10 large ones
  double gap = 0.02;              // m between neighbouring large circles (cell pitch − 6 cm)
  Eigen::Vector2d at{0.48, 0.0};  // the grid's centre on the table
  // Piles of tokens, each bottom first: the pile stands in its bottom token's cell, every token
  // resting on the one before it (the cells of the others stay empty).
  std::vector<std::vector<std::string>> stacks{};
};

// The token's dimensions at the robot's scale: a large square is a 5 cm cube, a small one a 3 cm
// cube; a large circle a disc 6 cm across and 3 cm high, a small one 3.6 cm across and 2.5 cm high.
struct TokenKind {
  bool large = true;
  bool square = true;
  std::string color;
  std::string id() const;  // "large_red_square"
};

// The tokens the board holds, in a fixed order (large before small, squares before circles, then
// by colour).
std::vector<TokenKind> board_tokens(BoardSpec::Tokens which);
ObjectSpec token_object(const TokenKind& kind);
// The token an id names, if it is one.
std::optional<TokenKind> token_of(const std::string& id);

// The grid: 5 columns across the table (y) and as many rows as the tokens need (x), centred on
// `at`; the tokens shuffled over its cells, squares at a yaw in [-π/4, π/4); the stacks piled
// up in their bottom tokens' cells.
std::vector<ObjectSpec> lay_out_board(const BoardSpec& board, std::uint32_t seed);

}  // namespace osm::sim
