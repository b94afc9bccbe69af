// Speech out into speech in — see closed_loop.hpp.
#include "hal/speech/closed_loop.hpp"

#include <chrono>

#include "engine/language/lexicon.hpp"
#include "hal/speech/recognizer_grammar.hpp"

namespace osm::hal::speech {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

}  // namespace

std::size_t ClosedLoop::exact() const {
  std::size_t n = 0;
  for (const Trial& t : trials) n += t.exact();
  return n;
}

double ClosedLoop::audio_s() const {
  double s = 0;
  for (const Trial& t : trials) s += t.audio_s;
  return s;
}

ClosedLoop closed_loop(Synthesizer& voice, Recognizer& ears,
                       const std::vector<std::string>& texts) {
  ClosedLoop out;
  for (const std::string& text : texts) {
    Trial trial;
    for (const std::string& w : Lexicon::words(text))
      if (!silent(w)) trial.said += (trial.said.empty() ? "" : " ") + w;
    auto start = Clock::now();
    const Audio audio = voice.speak(text);
    out.synthesis_s += since(start);
    trial.audio_s = audio.seconds();
    start = Clock::now();
    trial.heard = ears.decode(audio);
    out.decoding_s += since(start);
    out.trials.push_back(std::move(trial));
  }
  return out;
}

}  // namespace osm::hal::speech
