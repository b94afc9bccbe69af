// The Token Test's board — see board.hpp.
#include "sim/board.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>

namespace osm::sim {
namespace {

constexpr const char* kColors[] = {"red", "yellow", "green", "blue", "white"};
constexpr int kColumns = 5;
constexpr double kLargeCircle = 0.06;  // m across: the widest token, which sets the cell pitch

// A number in [0, 1) from the generator's top 53 bits (the same on every platform, unlike the
// standard distributions).
double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

}  // namespace

std::string TokenKind::id() const {
  return std::string(large ? "large_" : "small_") + color + (square ? "_square" : "_circle");
}

std::vector<TokenKind> board_tokens(BoardSpec::Tokens which) {
  std::vector<TokenKind> out;
  for (const bool large : {true, false}) {
    if (!large && which == BoardSpec::Tokens::Large) break;
    for (const bool square : {true, false}) {
      for (const char* color : kColors) out.push_back({large, square, color});
    }
  }
  return out;
}

ObjectSpec token_object(const TokenKind& kind) {
  ObjectSpec o;
  o.id = kind.id();
  o.color = kind.color;
  o.mass = 0.08;
  if (kind.square) {
    o.shape = Shape::Box;
    const double side = kind.large ? 0.05 : 0.03;
    o.size = {side, side, side};
  } else {
    o.shape = Shape::Cylinder;
    o.size = kind.large ? Eigen::Vector3d{0.03, 0, 0.03} : Eigen::Vector3d{0.018, 0, 0.025};
  }
  return o;
}

std::optional<TokenKind> token_of(const std::string& id) {
  for (const TokenKind& k : board_tokens(BoardSpec::Tokens::All)) {
    if (k.id() == id) return k;
  }
  return std::nullopt;
}

std::vector<ObjectSpec> lay_out_board(const BoardSpec& board, std::uint32_t seed) {
  std::vector<TokenKind> tokens = board_tokens(board.tokens);
  // Its own stream of the run's seed, apart from the physics' and the camera's.
  std::mt19937_64 rng(0x70CE4B0A2Dull ^ (std::uint64_t{seed} * 0x9E3779B97F4A7C15ull));
  for (std::size_t i = tokens.size() - 1; i > 0; --i) {  // Fisher–Yates
    std::swap(tokens[i], tokens[static_cast<std::size_t>(rng() % (i + 1))]);
  }
  const int rows = static_cast<int>((tokens.size() + kColumns - 1) / kColumns);
  const double pitch = kLargeCircle + board.gap;
  std::vector<ObjectSpec> out;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    ObjectSpec o = token_object(tokens[i]);
    const int row = static_cast<int>(i) / kColumns, column = static_cast<int>(i) % kColumns;
    o.at =
        board.at + pitch * Eigen::Vector2d((row - (rows - 1) / 2.0), column - (kColumns - 1) / 2.0);
    if (tokens[i].square) o.yaw = (unit(rng) - 0.5) * M_PI / 2;
    out.push_back(std::move(o));
  }
  // The piles, bottom up, in their bottom tokens' cells.
  const auto token = [&](const std::string& id) -> ObjectSpec& {
    return *std::find_if(out.begin(), out.end(), [&](const ObjectSpec& o) { return o.id == id; });
  };
  for (const std::vector<std::string>& stack : board.stacks) {
    for (std::size_t i = 1; i < stack.size(); ++i) {
      const ObjectSpec& below = token(stack[i - 1]);
      ObjectSpec& above = token(stack[i]);
      above = resting_on(above, below, below.at, below.bottom);
    }
  }
  return out;
}

}  // namespace osm::sim
