// thesis §4.5.5: speech in — pocketsphinx (CMU Sphinx, as Trisk used Sphinx 4) decoding 16 kHz
// audio against the parser's own grammar and lexicon (recognizer_grammar.hpp), so what it hears
// is always a sentence the parser can read. One decoder; decoding is deterministic.
#pragma once
#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "hal/speech/audio.hpp"
#include "hal/speech/recognizer_grammar.hpp"

struct ps_decoder_s;

namespace osm::hal::speech {

// Where Debian's pocketsphinx-en-us puts the US English acoustic model and CMUdict, and the
// decoder's weights: measured on the Token Test closed loop (`osm bench speech`, docs/speech.md)
// — a lower language weight than pocketsphinx's 6.5 and insertion penalties that favour fewer,
// longer words; the noise-subtraction front end is off for clean audio (turn it on for a
// microphone in a noisy room).
struct RecognizerModel {
  std::string acoustic = "/usr/share/pocketsphinx/model/en-us/en-us";
  std::string cmudict = "/usr/share/pocketsphinx/model/en-us/cmudict-en-us.dict";
  double language_weight = 4;
  double word_insertion = 0.2;
  double phone_insertion = 2;
  bool remove_noise = false;
};

class Recognizer {
 public:
  // SpeechError when the model cannot be loaded or the grammar is refused.
  Recognizer(const RecognizerGrammar& grammar, const RecognizerModel& model = {});
  ~Recognizer();
  Recognizer(const Recognizer&) = delete;
  Recognizer& operator=(const Recognizer&) = delete;

  // The acoustic model's sample rate. Audio recorded at a lower rate (telephone speech at 8 kHz)
  // lacks the upper half of the band the model listens to and is decoded wrongly: refused.
  static constexpr int kModelRate = 16000;

  // The words of one utterance (lower case, single spaces; empty if it heard none). Audio at a
  // higher rate is resampled to 16 kHz first, and framed in 0.3 s of silence; audio at a lower
  // rate is a SpeechError saying the rate it needs.
  std::string decode(const Audio& utterance);
  // The same for a WAV file (read_wav); errors name the file.
  std::string decode_file(const std::string& wav);

 private:
  ps_decoder_s* decoder_ = nullptr;
  void* config_ = nullptr;
};

// The Trisk recognizer: the grammar and lexicon under `language` (behaviors/language), with its
// pronunciations.dict before CMUdict.
std::unique_ptr<Recognizer> trisk_recognizer(const std::string& language,
                                             const RecognizerModel& model = {});

}  // namespace osm::hal::speech
