// `osm bench speech`: the speech closed loop (thesis §4.5.5) over every utterance of the
// Token Test scenarios — spoken by espeak-ng, decoded by pocketsphinx with the grammar made from
// Trisk's own (hal/speech/closed_loop.hpp).
//
//  utterances             how many (scenarios/token_test, every say event)
//  exact_share            the share decoded word for word (the speech suite asserts >= 0.95)
//  decode_s_per_audio_s   pocketsphinx's wall time per second of audio (below 1: faster than
//                         the person speaks)
//  synth_s_per_audio_s    espeak-ng's, the same way
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/scenario.hpp"
#include "tools/cli/commands.hpp"
#include "tools/cli/data.hpp"
#ifdef OSM_SPEECH
#include "hal/speech/closed_loop.hpp"
#endif

namespace osm::cli {
namespace {

constexpr const char* kUsage =
    "usage: osm bench speech [--json]\n"
    "\n"
    "Speaks every utterance of the Token Test scenarios with espeak-ng, decodes it with\n"
    "pocketsphinx over Trisk's grammar and lexicon, and reports the share decoded exactly and\n"
    "the decoding and synthesis time per second of audio; lists the utterances missed.\n"
    "  --json   print one JSON object instead of a table\n";

}  // namespace

int bench_speech(std::span<const std::string_view> args) {
  bool json = false;
  if (int status = parse_bench_args(args, "speech", kUsage, json); status >= 0) return status;
#ifdef OSM_SPEECH
  std::vector<std::filesystem::path> files;
  for (const auto& f : std::filesystem::directory_iterator(OSM_SOURCE_DIR "/scenarios/token_test"))
    if (f.path().extension() == ".yaml") files.push_back(f.path());
  std::sort(files.begin(), files.end());
  std::vector<std::string> texts;
  for (const auto& f : files) {
    for (const sim::Event& e : sim::load_scenario(f.string()).events)
      if (e.kind == sim::Event::Kind::Say) texts.push_back(e.text);
  }
  hal::speech::Synthesizer voice;
  auto ears = hal::speech::trisk_recognizer(behaviors_dir() + "/language");
  const hal::speech::ClosedLoop loop = hal::speech::closed_loop(voice, *ears, texts);
  const double share = static_cast<double>(loop.exact()) / static_cast<double>(texts.size());
  if (json) {
    std::printf(
        "{\"utterances\": %zu, \"exact_share\": %.4f, \"decode_s_per_audio_s\": %.4f, "
        "\"synth_s_per_audio_s\": %.4f}\n",
        texts.size(), share, loop.decoding_s / loop.audio_s(), loop.synthesis_s / loop.audio_s());
    return 0;
  }
  for (const auto& t : loop.trials)
    if (!t.exact())
      std::printf("missed  said \"%s\"\n        heard \"%s\"\n", t.said.c_str(), t.heard.c_str());
  std::printf("%-24s %zu (%.1f s of audio)\n", "utterances", texts.size(), loop.audio_s());
  std::printf("%-24s %zu (%.1f %%)\n", "decoded exactly", loop.exact(), 100 * share);
  std::printf("%-24s %.3f\n", "decode s per audio s", loop.decoding_s / loop.audio_s());
  std::printf("%-24s %.3f\n", "synthesis s per audio s", loop.synthesis_s / loop.audio_s());
  return 0;
#else
  std::fputs("osm bench speech: this osm was built without speech (meson option speech)\n", stderr);
  return 2;
#endif
}

}  // namespace osm::cli
