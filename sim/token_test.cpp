// thesis §5.2 — the Token Test's items and the scenario each is; see token_test.hpp.
#include "sim/token_test.hpp"

#include <algorithm>
#include <fstream>
#include <map>

namespace osm::sim {
namespace {

std::string trimmed(const std::string& s) {
  const std::size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return {};
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// How long the robot has for an item: the look, then 40 s for each thing the rule names (a token
// to touch, move or lift), at least two; and past any time the rule gives.
double item_duration(const Scenario& scored, double look_s) {
  std::size_t things = 0;
  double until = 0;
  for (const Expectation& e : scored.expectations) {
    if (!e.never) things += e.kind == Expectation::Kind::Touched ? e.objects.size() : 1;
    until = std::max(until, e.within_s.value_or(0) + 1);
  }
  return std::max(until, look_s + 40.0 * static_cast<double>(std::max<std::size_t>(things, 2)));
}

// The item's utterances as events: said at `look_s`, and each after a " / " 3 s after the one
// before ("Pick up the red circle. / No, the white rectangle.").
std::string said(const std::string& text, double look_s) {
  std::string events;
  double at = look_s;
  for (std::size_t from = 0; from <= text.size(); at += 3) {
    const std::size_t to = std::min(text.find(" / ", from), text.size());
    events +=
        "  - {at: " + std::to_string(at) + ", say: " + quoted(text.substr(from, to - from)) + "}\n";
    from = to + 3;
  }
  return events;
}

std::string scenario_text(const TokenTestItem& item, std::uint32_t seed, double look_s,
                          double duration_s) {
  const bool large = item.part == "I" || item.part == "III" || item.part == "V";
  return "name: token-test-" + item.part + "-" + std::to_string(item.number) +
         "\nseed: " + std::to_string(seed) + "\nduration: " + std::to_string(duration_s) +
         "\nmotivations: [collision, social]\npick_up: show\nscene:\n  board: {tokens: " +
         (large ? "large" : "all") + ", gap: 0.02}\nevents:\n" + said(item.text, look_s) +
         "expect: " + item.rule + "\n";
}

}  // namespace

std::vector<TokenTestItem> load_token_test_items(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ScenarioError(path + ": cannot read the Token Test's items");
  std::vector<TokenTestItem> items;
  std::map<std::string, int> numbered;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    const std::string content = trimmed(line);
    if (content.empty() || content.front() == '#') continue;
    const std::string where = path + ":" + std::to_string(n) + ": ";
    const std::size_t a = content.find('|');
    const std::size_t b = a == std::string::npos ? a : content.find('|', a + 1);
    if (b == std::string::npos) {
      throw ScenarioError(where + "an item is 'PART | what is said | rule', not '" + content + "'");
    }
    TokenTestItem item{trimmed(content.substr(0, a)), trimmed(content.substr(a + 1, b - a - 1)),
                       trimmed(content.substr(b + 1)), n};
    if (std::find(kTokenTestParts.begin(), kTokenTestParts.end(), item.part) ==
        kTokenTestParts.end()) {
      throw ScenarioError(where + "part: '" + item.part + "' is none of I, II, III, IV, V");
    }
    if (item.text.empty()) throw ScenarioError(where + "what is said: empty");
    if (item.rule.empty()) throw ScenarioError(where + "rule: empty");
    item.number = ++numbered[item.part];
    try {
      token_test_scenario(item, path, 1);
    } catch (const ScenarioError& e) {
      throw ScenarioError(where + "rule: " + e.what());
    }
    items.push_back(std::move(item));
  }
  if (items.empty()) throw ScenarioError(path + ": no items");
  return items;
}

Scenario token_test_scenario(const TokenTestItem& item, const std::string& file, std::uint32_t seed,
                             double look_s) {
  const std::string name = file + ":" + std::to_string(item.line);
  // Read once for what the rule names, then with the time that gives.
  const Scenario scored = parse_scenario(scenario_text(item, seed, look_s, 1e4), name);
  Scenario s =
      parse_scenario(scenario_text(item, seed, look_s, item_duration(scored, look_s)), name);
  s.file = name;
  return s;
}

}  // namespace osm::sim
