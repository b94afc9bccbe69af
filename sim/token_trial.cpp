// thesis §5.2 — a Token Test item as a scenario; see token_trial.hpp.
#include "sim/token_trial.hpp"

namespace osm::sim {

std::string token_phrase(const TokenKind& token, bool sizes) {
  return std::string("the ") + (sizes ? (token.large ? "large " : "small ") : "") + token.color +
         (token.square ? " square" : " circle");
}

TokenTrial touch_trial(const BoardSpec& board, std::uint32_t seed,
                       const std::vector<TokenKind>& tokens, bool sizes) {
  TokenTrial trial;
  trial.board = board;
  trial.seed = seed;
  trial.say = "Touch";
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    trial.say += (i == 0 ? " " : " and ") + token_phrase(tokens[i], sizes);
    trial.touch.push_back(tokens[i].id());
  }
  trial.say += ".";
  return trial;
}

Scenario trial_scenario(const TokenTrial& trial) {
  Scenario s;
  s.file = "(token trial)";
  s.name = "token-trial";
  s.seed = trial.seed;
  const double within = trial.look_s + trial.patience_s * static_cast<double>(trial.touch.size());
  s.duration_s = within;
  s.motivations = {"collision", "social"};
  s.board = trial.board;
  Event say;
  say.when.at_s = trial.look_s;
  say.text = trial.say;
  s.events.push_back(say);
  Expectation touched;
  touched.kind = Expectation::Kind::Touched;
  touched.objects = trial.touch;
  touched.in_order = touched.only = true;
  touched.within_s = within;
  touched.text = "touched exactly what \"" + trial.say + "\" names, in order";
  s.expectations.push_back(touched);
  return s;
}

}  // namespace osm::sim
