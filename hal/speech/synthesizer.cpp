// Speech out with espeak-ng — see synthesizer.hpp.
#include "hal/speech/synthesizer.hpp"

#include <espeak-ng/speak_lib.h>

#include <atomic>

namespace osm::hal::speech {
namespace {

std::atomic<bool> g_alive{false};
int g_rate = 0;  // espeak-ng's sample rate, once it started; 0 before

// espeak-ng started once for the process and never terminated: started again after
// espeak_Terminate, a second Synthesizer's first utterance (or the process's exit) now and then
// never returned — its queue thread waiting on a condition nobody signalled.
int start_espeak() {
  static const int rate = espeak_Initialize(AUDIO_OUTPUT_SYNCHRONOUS, 0, nullptr, 0);
  return rate;
}

int collect(short* samples, int count, espeak_EVENT* events) {
  auto* out = static_cast<Audio*>(events->user_data);
  if (samples != nullptr && out != nullptr)
    out->samples.insert(out->samples.end(), samples, samples + count);
  return 0;  // go on
}

}  // namespace

Synthesizer::Synthesizer(const Voice& voice) {
  if (g_alive.exchange(true)) throw SpeechError("espeak-ng: one synthesizer at a time");
  g_rate = start_espeak();
  if (g_rate <= 0) {
    g_alive = false;
    throw SpeechError("espeak-ng could not start (its data: Debian's espeak-ng-data)");
  }
  espeak_SetSynthCallback(collect);
  if (espeak_SetVoiceByName(voice.name.c_str()) != EE_OK) {
    g_alive = false;
    throw SpeechError("espeak-ng has no voice '" + voice.name + "'");
  }
  espeak_SetParameter(espeakRATE, voice.words_per_minute, 0);
}

Synthesizer::~Synthesizer() { g_alive = false; }

Audio Synthesizer::speak(const std::string& text) {
  Audio out{g_rate, {}};
  const espeak_ERROR e = espeak_Synth(text.c_str(), text.size() + 1, 0, POS_CHARACTER, 0,
                                      espeakCHARS_UTF8, nullptr, &out);
  if (e != EE_OK) throw SpeechError("espeak-ng could not speak \"" + text + "\"");
  // (Synchronous output: espeak_Synth has returned every sample; nothing to wait for.)
  return resample(out, 16000);
}

}  // namespace osm::hal::speech
