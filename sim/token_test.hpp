// thesis §5.2: the Token Test (De Renzi and Vignolo) as a clinician gives it — its items, each said
// to the robot on a fresh board of the part's tokens, scored by the item's rule. The items are a
// data file (scenarios/token_test/items.txt), one a line:
//
//   PART | what is said | how it is scored
//
// PART is I … V; the rule is a YAML flow list of the scenario format's expectations
// (docs/scenarios.md): `[{touched: [large_red_circle], only: true}]`. Parts I, III and V are
// given on the board of the 10 large tokens, II and IV on all 20 (BoardSpec), laid out from the
// seed; the item is said once the robot has looked for `look_s` (an item of several utterances,
// "Pick up the red circle. / No, the white rectangle.", says each 3 s after the one before).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "sim/scenario.hpp"

namespace osm::sim {

struct TokenTestItem {
  std::string part;  // "I" … "V"
  std::string text;  // "Touch the red circle."
  std::string rule;  // the expectations, as written
  int line = 0;      // in the items file
  int number = 0;    // within its part, from 1
};

// The parts in the test's order.
inline const std::vector<std::string> kTokenTestParts = {"I", "II", "III", "IV", "V"};

// The items of `path`; a ScenarioError naming the file, the line and what is wrong for a line that
// is not an item (an unknown part, a missing field, a rule the scenario format refuses).
std::vector<TokenTestItem> load_token_test_items(const std::string& path);

// The scenario an item is on `seed`: the part's board, the item said after `look_s`, the rule's
// expectations, and time for the robot to do it.
Scenario token_test_scenario(const TokenTestItem& item, const std::string& file, std::uint32_t seed,
                             double look_s = 3);

}  // namespace osm::sim
