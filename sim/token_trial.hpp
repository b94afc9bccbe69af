// thesis §5.2: one Token Test item as a scenario — the board laid out from a seed, the robot
// given time to look, the item said, and what the hand must touch (in that order, nothing else).
// The benchmark of the board (`osm bench tokens`) and the tests make their trials this way.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "sim/board.hpp"
#include "sim/scenario.hpp"

namespace osm::sim {

struct TokenTrial {
  BoardSpec board;
  std::uint32_t seed = 1;
  double look_s = 3;          // the robot looks at the board this long before the item is said
  double patience_s = 20;     // ... and has this long after it for each token to touch
  std::string say;            // "Touch the large red circle."
  std::vector<std::string> touch;  // the tokens the hand must touch, in order, and only them
};

// The noun phrase a clinician uses for a token: "the large red circle" (`sizes` false: "the red
// circle").
std::string token_phrase(const TokenKind& token, bool sizes = true);

// "Touch <phrase> and <phrase>." for the tokens given.
TokenTrial touch_trial(const BoardSpec& board, std::uint32_t seed,
                       const std::vector<TokenKind>& tokens, bool sizes = true);

// The scenario the trial is: motivations collision and social, the board, the item said after
// the look, and the expectation that the hand touched exactly `touch`, in order, in time.
Scenario trial_scenario(const TokenTrial& trial);

}  // namespace osm::sim
