// Thesis §4.5.5: speech out into speech in — each utterance spoken by the synthesizer,
// heard by the recognizer, and compared with the words said (Lexicon::words: lower case, no
// punctuation; a question mark is not heard). The speech suite's test and `osm bench speech`
// run it over the Token Test's utterances.
#pragma once
#include <string>
#include <vector>

#include "hal/speech/recognizer.hpp"
#include "hal/speech/synthesizer.hpp"

namespace osm::hal::speech {

struct Trial {
  std::string said;   // the words, as the parser reads them
  std::string heard;  // what the recognizer decoded
  double audio_s = 0;
  bool exact() const { return heard == said; }
};

struct ClosedLoop {
  std::vector<Trial> trials;
  double synthesis_s = 0, decoding_s = 0;  // wall time (a benchmark's figure, never a test's)
  std::size_t exact() const;
  double audio_s() const;
};

ClosedLoop closed_loop(Synthesizer& voice, Recognizer& ears, const std::vector<std::string>& texts);

}  // namespace osm::hal::speech
