// thesis §4.5.5: the audio the speech backends pass around — 16-bit mono PCM at a sample rate,
// read from and written to WAV files, and resampled (the recognizer's acoustic model takes
// 16 kHz; espeak-ng speaks at 22.05 kHz).
#pragma once
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/base/errors.hpp"

namespace osm::hal::speech {

class SpeechError : public osm::RuntimeError {
 public:
  using osm::RuntimeError::RuntimeError;
};

struct Audio {
  int rate = 16000;  // samples a second
  std::vector<std::int16_t> samples;
  double seconds() const { return static_cast<double>(samples.size()) / rate; }
};

// A WAV file of PCM (8-, 16-, 24- or 32-bit) or IEEE float (32- or 64-bit) samples, plain or
// as WAVE_FORMAT_EXTENSIBLE's sub-format, mono or (mixed down) stereo, at 8 000 to 96 000 samples
// a second, as 16-bit samples; SpeechError naming the file and what is wrong otherwise.
Audio read_wav(const std::string& path);
void write_wav(const std::string& path, const Audio& audio);

// Band-limited resampling (a windowed-sinc low-pass at the lower Nyquist frequency).
Audio resample(const Audio& audio, int rate);

}  // namespace osm::hal::speech
