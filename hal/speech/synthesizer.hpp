// thesis §4.5.5: speech out — espeak-ng speaking the robot's utterances as audio (Trisk used a
// commercial synthesizer). espeak-ng keeps one global state per process, so only one
// Synthesizer lives at a time; it starts espeak-ng once for the process (restarted, it hung) and
// its state carries over from one Synthesizer to the next.
#pragma once
#include <string>

#include "hal/speech/audio.hpp"

namespace osm::hal::speech {

// espeak-ng's US English with its "f2" voice variant at 160 words a minute: of the variants and
// rates tried, the one the recognizer hears best (docs/speech.md).
struct Voice {
  std::string name = "en-us+f2";
  int words_per_minute = 160;
};

class Synthesizer {
 public:
  // SpeechError when espeak-ng or its voice data (Debian's espeak-ng-data) are missing, or when
  // another Synthesizer is alive.
  explicit Synthesizer(const Voice& voice = {});
  ~Synthesizer();
  Synthesizer(const Synthesizer&) = delete;
  Synthesizer& operator=(const Synthesizer&) = delete;

  // `text` spoken, at 16 kHz (the recognizer's rate; espeak-ng speaks at 22.05 kHz).
  Audio speak(const std::string& text);
};

}  // namespace osm::hal::speech
