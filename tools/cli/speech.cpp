// `osm listen FILE.wav…` and `osm speak TEXT FILE.wav`: speech in and out from audio (thesis
// §4.5.5; hal/speech) — what the robot would hear in a recording, and an utterance spoken to a
// WAV file (for a scenario's say_audio event). And the speaker behind `osm run --speak DIR`.
#include <cstdio>
#include <string>
#include <vector>

#include "tools/cli/args.hpp"
#include "tools/cli/commands.hpp"
#include "tools/cli/data.hpp"
#include "tools/cli/speech.hpp"
#ifdef OSM_SPEECH
#include "hal/speech/recognizer.hpp"
#include "hal/speech/synthesizer.hpp"
#endif

namespace osm::cli {
namespace {

constexpr const char* kListenUsage =
    "usage: osm listen FILE.wav [FILE.wav ...]\n"
    "\n"
    "Decodes each recording (WAV: 8- to 32-bit PCM or 32/64-bit float, mono or stereo, at\n"
    "16 000 to 96 000 samples a second) with the speech recognizer over Trisk's grammar and\n"
    "lexicon, and prints the words heard, one line a file (empty: nothing heard). A recording\n"
    "at a lower rate (8 kHz telephone audio) is refused: the recognizer needs 16 kHz.\n"
    "Exit status: 0 decoded, 2 bad usage, an unreadable or refused file or a build without\n"
    "speech.\n";

constexpr const char* kSpeakUsage =
    "usage: osm speak TEXT FILE.wav\n"
    "\n"
    "Speaks TEXT with espeak-ng into FILE.wav (16 kHz, 16-bit mono), e.g. for a scenario's\n"
    "say_audio event. Exit status: 0 written, 2 bad usage or a build without speech.\n";

constexpr const char* kNoSpeech =
    "this osm was built without speech (meson option speech; tools/setup.sh installs "
    "pocketsphinx and espeak-ng)\n";

}  // namespace

#ifdef OSM_SPEECH

int listen(std::span<const std::string_view> args) {
  std::vector<std::string> files;
  Args command("listen", kListenUsage);
  command.app().add_option("FILES", files)->required();
  if (const std::optional<int> done = command.parse(args)) return *done;
  try {
    auto ears = hal::speech::trisk_recognizer(behaviors_dir() + "/language");
    for (const std::string& file : files) std::printf("%s\n", ears->decode_file(file).c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "osm listen: %s\n", e.what());
    return 2;
  }
}

int speak(std::span<const std::string_view> args) {
  std::string text, out;
  Args command("speak", kSpeakUsage);
  command.app().add_option("TEXT", text)->required();
  command.app().add_option("OUT", out)->required();
  if (const std::optional<int> done = command.parse(args)) return *done;
  try {
    hal::speech::Synthesizer voice;
    hal::speech::write_wav(out, voice.speak(text));
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "osm speak: %s\n", e.what());
    return 2;
  }
}

std::unique_ptr<sim::RunObserver> speaker(const std::string& dir) {
  struct Speaker : sim::RunObserver {
    explicit Speaker(std::string d) : dir(std::move(d)) {}
    void said(const std::string& text, double now_s) override {
      char name[64];
      std::snprintf(name, sizeof name, "/said-%03d-%07.2fs.wav", ++count, now_s);
      hal::speech::write_wav(dir + name, voice.speak(text));
    }
    std::string dir;
    hal::speech::Synthesizer voice;
    int count = 0;
  };
  return std::make_unique<Speaker>(dir);
}

#else

int listen(std::span<const std::string_view> args) {
  if (wants_help(args)) return std::fputs(kListenUsage, stdout), 0;
  std::fprintf(stderr, "osm listen: %s", kNoSpeech);
  return 2;
}

int speak(std::span<const std::string_view> args) {
  if (wants_help(args)) return std::fputs(kSpeakUsage, stdout), 0;
  std::fprintf(stderr, "osm speak: %s", kNoSpeech);
  return 2;
}

std::unique_ptr<sim::RunObserver> speaker(const std::string&) { return nullptr; }

#endif

}  // namespace osm::cli
