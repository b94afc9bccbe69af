// thesis §5.2 — the Token Test's items and the scenario each is; see token_test.hpp.
#include "sim/token_test.hpp"

#include <algorithm>
#include <map>
#include <sstream>

#include "engine/base/input_file.hpp"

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

// The item's utterances: split at " / " (said 3 s after the one before) and " // " (said once
// the robot has finished what it was doing), each with whether it waits so.
std::vector<std::pair<std::string, bool>> utterances(const std::string& text) {
  std::vector<std::pair<std::string, bool>> out;
  bool waits = false;
  for (std::size_t from = 0; from <= text.size();) {
    const std::size_t slash = std::min(text.find(" / ", from), text.find(" // ", from));
    const std::size_t to = std::min(slash, text.size());
    out.emplace_back(text.substr(from, to - from), waits);
    waits = to < text.size() && text.compare(to, 4, " // ") == 0;
    from = to + (waits ? 4 : 3);
  }
  return out;
}

// How long the robot has for an item: the look, then 40 s for each thing the rule names (a token
// to touch, move or lift), at least two — or, for a corpus item whose rule is of what is said
// and that nothing moves, 30 s (time enough for a wrong answer to be an act); 40 s more for each
// utterance that waits for the robot to finish; and past any time the rule gives.
double item_duration(const Scenario& scored, const std::string& text, double look_s, bool corpus) {
  std::size_t things = 0, spoken = 0;
  double until = 0;
  for (const Expectation& e : scored.expectations) {
    const bool talk = e.kind == Expectation::Kind::Said || e.kind == Expectation::Kind::Still;
    if (!e.never && !talk) things += e.kind == Expectation::Kind::Touched ? e.objects.size() : 1;
    spoken += talk;
    until = std::max(until, e.within_s.value_or(0) + 1);
  }
  double waits = 0;
  for (const auto& [said, waiting] : utterances(text)) waits += waiting ? 40 : 3;
  const double acting = things > 0 || spoken == 0 || !corpus
                            ? 40.0 * static_cast<double>(std::max<std::size_t>(things, 2))
                            : 30.0;
  return std::max(until, look_s + acting + waits);
}

// The item's utterances as events: the first said at `look_s`, each after " / " 3 s after the one
// before, each after " // " once the robot is idle ("Touch the red square. // What did you
// touch?").
std::string said(const std::string& text, double look_s) {
  std::string events;
  double at = look_s;
  for (const auto& [utterance, waits] : utterances(text)) {
    events += "  - {" + (waits ? std::string("when: {idle: 2}") : "at: " + std::to_string(at)) +
              ", say: " + quoted(utterance) + "}\n";
    at += 3;
  }
  return events;
}

std::string scenario_text(const TokenTestItem& item, std::uint32_t seed, double look_s,
                          double duration_s) {
  const bool large = item.part == "I" || item.part == "III" || item.part == "V";
  const std::string board =
      item.board.empty() ? std::string("tokens: ") + (large ? "large" : "all") : item.board;
  return "name: token-test-" + item.part + "-" + std::to_string(item.number) +
         "\nseed: " + std::to_string(seed) + "\nduration: " + std::to_string(duration_s) +
         "\nmotivations: [collision, social]\npick_up: " + (item.hold ? "hold" : "show") +
         "\nscene:\n  board: {" + board + ", gap: 0.02}\nevents:\n" + said(item.text, look_s) +
         "expect: " + item.rule + "\n";
}

// A line's fields split at " | " (a rule's regular expressions may hold '|'s of their own: the
// fields before the rule are split first).
std::vector<std::string> fields(const std::string& content, std::size_t n) {
  std::vector<std::string> out;
  std::size_t from = 0;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const std::size_t bar = content.find('|', from);
    if (bar == std::string::npos) return {};
    out.push_back(trimmed(content.substr(from, bar - from)));
    from = bar + 1;
  }
  out.push_back(trimmed(content.substr(from)));
  return out;
}

// An items file is at most this large (the Token Test's is 11 KB, the language corpus 72 KB).
constexpr std::size_t kMaxItemsBytes = 8 << 20;

// The items of a file whose lines have `n` fields, each read by `read` (which fills the item
// from the fields, or throws a ScenarioError saying what is wrong).
template <class Read>
std::vector<TokenTestItem> load_items(const std::string& path, std::size_t n, const char* form,
                                      Read&& read) {
  std::istringstream in;
  try {
    in.str(read_input(path, kMaxItemsBytes, "the items"));
  } catch (const InputError& e) {
    throw ScenarioError(e.what());
  }
  std::vector<TokenTestItem> items;
  std::map<std::string, int> numbered;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::string content = trimmed(line);
    if (content.empty() || content.front() == '#') continue;
    const std::string where = path + ":" + std::to_string(number) + ": ";
    const std::vector<std::string> f = fields(content, n);
    if (f.empty()) {
      throw ScenarioError(where + "an item is '" + form + "', not '" + content + "'");
    }
    TokenTestItem item;
    item.line = number;
    try {
      read(f, item);
    } catch (const ScenarioError& e) {
      throw ScenarioError(where + e.what());
    }
    if (item.text.empty()) throw ScenarioError(where + "what is said: empty");
    if (item.rule.empty()) throw ScenarioError(where + "rule: empty");
    item.number = ++numbered[item.part];
    try {
      token_test_scenario(item, path, 1);
    } catch (const ScenarioError& e) {
      throw ScenarioError(where + (item.board.empty() ? "rule: " : "board or rule: ") + e.what());
    }
    items.push_back(std::move(item));
  }
  if (items.empty()) throw ScenarioError(path + ": no items");
  return items;
}

}  // namespace

std::vector<TokenTestItem> load_token_test_items(const std::string& path) {
  return load_items(path, 3, "PART | what is said | rule", [](const auto& f, TokenTestItem& item) {
    item.part = f[0];
    item.text = f[1];
    item.rule = f[2];
    if (std::find(kTokenTestParts.begin(), kTokenTestParts.end(), item.part) ==
        kTokenTestParts.end()) {
      throw ScenarioError("part: '" + item.part + "' is none of I, II, III, IV, V");
    }
  });
}

std::vector<TokenTestItem> load_corpus_items(const std::string& path) {
  return load_items(
      path, 4, "KIND | BOARD | what is said | rule", [](const auto& f, TokenTestItem& item) {
        item.part = f[0];
        item.text = f[2];
        item.rule = f[3];
        item.hold = true;
        const std::size_t comma = f[1].find(',');
        const std::string tokens = trimmed(f[1].substr(0, comma));
        if (tokens != "large" && tokens != "all") {
          throw ScenarioError("board: '" + tokens + "' is neither large nor all");
        }
        item.board = "tokens: " + tokens + (comma == std::string::npos ? "" : f[1].substr(comma));
        if (item.part.empty()) throw ScenarioError("kind: empty");
      });
}

Scenario token_test_scenario(const TokenTestItem& item, const std::string& file, std::uint32_t seed,
                             double look_s) {
  const std::string name = file + ":" + std::to_string(item.line);
  // Read once for what the rule names, then with the time that gives.
  const Scenario scored = parse_scenario(scenario_text(item, seed, look_s, 1e4), name);
  Scenario s =
      parse_scenario(scenario_text(item, seed, look_s,
                                   item_duration(scored, item.text, look_s, !item.board.empty())),
                     name);
  s.file = name;
  return s;
}

}  // namespace osm::sim
