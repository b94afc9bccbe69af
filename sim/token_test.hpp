// thesis §5.2: the Token Test (De Renzi and Vignolo) as a clinician gives it — its items, each said
// to the robot on a fresh board of the part's tokens, scored by the item's rule. The items are a
// data file (scenarios/token_test/items.txt), one a line:
//
//   PART | what is said | how it is scored
//
// PART is I … V; the rule is a YAML flow list of the scenario format's expectations
// (README.md "Scenarios"): `[{touched: [large_red_circle], only: true}]`. Parts I, III and V are
// given on the board of the 10 large tokens, II and IV on all 20 (BoardSpec), laid out from the
// seed; the item is said once the robot has looked for `look_s` (an item of several utterances,
// "Pick up the red circle. / No, the white rectangle.", says each 3 s after the one before; one
// after " // " once the robot has finished what it was doing: the scenario trigger `idle`).
//
// A corpus of what people say (scenarios/language/, its README) is items of the same kind with
// the board each is said on:
//
//   KIND | BOARD | what is said | how it is scored
//
// BOARD is `large` or `all`, optionally with stacks (`large, stacks: [[A, B]]`: B on A).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "sim/scenario.hpp"

namespace osm::sim {

struct TokenTestItem {
  std::string part;     // "I" … "V"; a corpus item's kind
  std::string text;     // "Touch the red circle."
  std::string rule;     // the expectations, as written
  int line = 0;         // in the items file
  int number = 0;       // within its part, from 1
  std::string board{};  // the board's fields, as a YAML flow map's inside ("tokens: large, …")
  bool hold{false};     // a "pick up" holds (the thesis's PickUp), rather than shows and puts back
};

// The parts in the test's order.
inline const std::vector<std::string> kTokenTestParts = {"I", "II", "III", "IV", "V"};

// The items of `path`; a ScenarioError naming the file, the line and what is wrong for a line that
// is not an item (an unknown part, a missing field, a rule the scenario format refuses).
std::vector<TokenTestItem> load_token_test_items(const std::string& path);
// The items of a corpus file (KIND | BOARD | said | rule); errors the same way. Its pick-ups hold.
std::vector<TokenTestItem> load_corpus_items(const std::string& path);

// The scenario an item is on `seed`: the part's board (or the item's), the item said after
// `look_s`, the rule's expectations, and time for the robot to do it.
Scenario token_test_scenario(const TokenTestItem& item, const std::string& file, std::uint32_t seed,
                             double look_s = 3);

}  // namespace osm::sim
