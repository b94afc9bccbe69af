// Speech in and out from audio (hal/speech; thesis §4.5.5): the recognizer's grammar is the
// parser's, WAV files and resampling keep the signal, bad input is named, and the closed loop —
// every utterance of the Token Test spoken by espeak-ng and decoded by pocketsphinx — hears at
// least 95 % of them word for word.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "engine/language/grammar.hpp"
#include "engine/language/lexicon.hpp"
#include "engine/language/parser.hpp"
#include "hal/speech/closed_loop.hpp"
#include "hal/speech/recognizer.hpp"
#include "hal/speech/recognizer_grammar.hpp"
#include "sim/scenario.hpp"

namespace osm::hal::speech {
namespace {

const std::string kLanguage = std::string(OSM_SOURCE_DIR) + "/behaviors/language";
const std::vector<std::string> kDictionaries = {kLanguage + "/pronunciations.dict",
                                                RecognizerModel{}.cmudict};

std::vector<std::string> token_test_utterances();

RecognizerGrammar trisk_grammar() {
  return recognizer_grammar(Grammar::load(kLanguage + "/spoken.cfg"),
                            Lexicon::load(kLanguage + "/lexicon.txt"), kDictionaries);
}

// The words the JSGF text names (everything outside <rule> references and punctuation).
std::set<std::string> jsgf_words(const std::string& jsgf) {
  std::set<std::string> out;
  std::istringstream lines(jsgf);
  for (std::string line; std::getline(lines, line);) {
    const std::size_t eq = line.find(" = ");
    if (eq == std::string::npos) continue;
    std::istringstream tokens(line.substr(eq + 3));
    for (std::string t; tokens >> t;) {
      if (t.back() == ';') t.pop_back();
      if (!t.empty() && t[0] != '<' && t[0] != '/' && t != "|") out.insert(t);
    }
  }
  return out;
}

TEST(RecognizerGrammar, TheRecognizerKnowsExactlyTheParsersWordsLessSpellingVariants) {
  const RecognizerGrammar g = trisk_grammar();
  EXPECT_NE(g.jsgf.find("public <Utterance> = <Said> | <Said> <QMark>;"), std::string::npos)
      << g.jsgf;
  // Each meaning equally likely: "the" weighs as much as "a" and "an" together.
  EXPECT_NE(g.jsgf.find("<Det> = /1.0000/ the | /0.5000/ a | /0.5000/ an;"), std::string::npos)
      << g.jsgf;
  EXPECT_NE(g.jsgf.find("<Verb> = /0.5000/ touch | /0.5000/ tap | /0.5000/ pick up"),
            std::string::npos)
      << g.jsgf;
  // A question mark is written, never heard.
  EXPECT_NE(g.jsgf.find("<QMark> = /1.0000/ <NULL>;"), std::string::npos) << g.jsgf;
  // What it hears the parser reads: the Token Test's sentences, by both grammars.
  const Lexicon words = Lexicon::load(kLanguage + "/lexicon.txt");
  const Parser spoken(Grammar::load(kLanguage + "/spoken.cfg"), words);
  const Parser parser(Grammar::load(kLanguage + "/grammar.cfg"), words);
  for (const std::string& u : token_test_utterances()) {
    EXPECT_TRUE(spoken.parse(u).ok()) << u << ": " << spoken.parse(u).message;
    EXPECT_TRUE(parser.parse(u).ok()) << u;
  }
  const Lexicon lexicon = Lexicon::load(kLanguage + "/lexicon.txt");
  std::set<std::string> lexicon_words;
  for (const LexicalEntry& e : lexicon.entries())
    lexicon_words.insert(e.words.begin(), e.words.end());
  const std::set<std::string> heard = jsgf_words(g.jsgf);
  for (const std::string& w : heard) EXPECT_TRUE(lexicon_words.count(w)) << w;
  // "colour" and "grey" sound like "color" and "gray" and mean the same: left out.
  for (const char* variant : {"colour", "grey"}) EXPECT_FALSE(heard.count(variant)) << variant;
  for (const char* kept : {"color", "gray", "liftable", "graspable"})
    EXPECT_TRUE(heard.count(kept)) << kept;
  // and the dictionary has a pronunciation for every word heard, the project's own too
  for (const std::string& w : heard) EXPECT_NE(g.dictionary.find(w + " "), std::string::npos) << w;
  EXPECT_NE(g.dictionary.find("liftable L IH F T AH B AH L\n"), std::string::npos);
  // Only the words marked heard=yes: the rewordings people use are read, not listened for.
  for (const char* reworded : {"grab", "leftmost", "could"}) EXPECT_FALSE(heard.count(reworded));
}

TEST(RecognizerGrammar, AWordWithNoPronunciationIsNamedWithItsLexiconLine) {
  const Lexicon lexicon = Lexicon::parse(
      "the : Det definite=yes heard=yes\nblock : Shape shape=block heard=yes\n"
      "zorbly : Color color=zorbly heard=yes\nglorp : Color color=glorp\n",
      "x.txt");
  const Grammar grammar = Grammar::parse("Utterance -> Det Color Shape\n", "g.cfg");
  try {
    recognizer_grammar(grammar, lexicon, kDictionaries);
    FAIL() << "accepted a word nobody can pronounce";
  } catch (const SpeechError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("x.txt:3: no pronunciation for 'zorbly' in ", 0), 0u)
        << e.what();
  }
}

TEST(Audio, AWavFileReadsBackAsWritten) {
  Audio a{16000, {}};
  for (int i = 0; i < 1000; ++i) a.samples.push_back(static_cast<std::int16_t>(i * 37 - 15000));
  const std::string path = ::testing::TempDir() + "osm-speech-roundtrip.wav";
  write_wav(path, a);
  const Audio b = read_wav(path);
  EXPECT_EQ(b.rate, 16000);
  EXPECT_EQ(b.samples, a.samples);
}

TEST(Audio, ANonWavFileIsRefusedNamingIt) {
  const std::string path = ::testing::TempDir() + "osm-speech-not.wav";
  std::ofstream(path) << "hello, this is text";
  try {
    read_wav(path);
    FAIL() << "read text as audio";
  } catch (const SpeechError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": not a WAV file (no RIFF/WAVE header)");
  }
  EXPECT_THROW(read_wav(path + ".missing"), SpeechError);
}

// A header's sample rate is trusted only within what recordings of speech have: a rate of 1 (or
// 0, or 2^32 - 1) would make resampling run for minutes, or hear nothing.
TEST(Audio, ASampleRateNoRecordingHasIsRefusedNamingIt) {
  const std::string path = ::testing::TempDir() + "osm-speech-rate.wav";
  for (int rate : {0, 1, 4000, -1}) {
    write_wav(path, Audio{rate, std::vector<std::int16_t>(100, 7)});
    try {
      read_wav(path);
      ADD_FAILURE() << "read a rate of " << rate;
    } catch (const SpeechError& e) {
      EXPECT_EQ(std::string(e.what()), path + ": a sample rate of " +
                                           std::to_string(static_cast<std::uint32_t>(rate)) +
                                           " a second; only 8000 to 96000 is read");
    }
  }
  write_wav(path, Audio{8000, std::vector<std::int16_t>(100, 7)});
  EXPECT_EQ(read_wav(path).rate, 8000);
}

// A WAV file of `format` (1 PCM, 3 float, 0xFFFE extensible holding `sub_format`) with `bits`
// a sample, mono at 16 kHz, holding `samples` (each already `bits` wide, little-endian).
std::string wav_file(const std::string& name, unsigned format, unsigned sub_format, unsigned bits,
                     const std::string& samples) {
  const auto le = [](std::string& out, std::uint32_t v, int bytes) {
    for (int i = 0; i < bytes; ++i) out += static_cast<char>((v >> (8 * i)) & 0xFF);
  };
  std::string fmt;
  // format, channels, rate, bytes a second, block, bits; extensible: extension size, valid bits,
  // channel mask, and the sub-format GUID (its first two bytes the sub-format's code).
  for (auto [v, bytes] : {std::pair{format, 2},
                          {1u, 2},
                          {16000u, 4},
                          {16000u * bits / 8, 4},
                          {bits / 8, 2},
                          {bits, 2}}) {
    le(fmt, v, bytes);
  }
  if (format == 0xFFFE) {
    for (auto [v, bytes] : {std::pair{22u, 2}, {bits, 2}, {4u, 4}, {sub_format, 2}})
      le(fmt, v, bytes);
    fmt += std::string("\x00\x00\x00\x00\x10\x00\x80\x00\x00\xAA\x00\x38\x9B\x71", 14);
  }
  std::string out = "RIFF";
  le(out, static_cast<std::uint32_t>(4 + 8 + fmt.size() + 8 + samples.size()), 4);
  out += "WAVEfmt ";
  le(out, static_cast<std::uint32_t>(fmt.size()), 4);
  out += fmt + "data";
  le(out, static_cast<std::uint32_t>(samples.size()), 4);
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path, std::ios::binary) << out + samples;
  return path;
}

std::string bytes_of(std::initializer_list<std::uint32_t> values, int width) {
  std::string out;
  for (std::uint32_t v : values)
    for (int i = 0; i < width; ++i) out += static_cast<char>((v >> (8 * i)) & 0xFF);
  return out;
}

// What ffmpeg and recorders write: WAVE_FORMAT_EXTENSIBLE holding PCM, 24-bit PCM, 32-bit float —
// each read as the same 16-bit samples; another sub-format is refused naming it.
TEST(Audio, ExtensibleTwentyFourBitAndFloatWavsAreRead) {
  const std::vector<std::int16_t> expect{100, -200, 16384};
  const std::string pcm16 = bytes_of({100, static_cast<std::uint16_t>(-200), 16384}, 2);
  EXPECT_EQ(read_wav(wav_file("osm-ext.wav", 0xFFFE, 1, 16, pcm16)).samples, expect);
  const std::string pcm24 =
      bytes_of({100u << 8, static_cast<std::uint32_t>(-200 * 256) & 0xFFFFFF, 16384u << 8}, 3);
  EXPECT_EQ(read_wav(wav_file("osm-24.wav", 1, 0, 24, pcm24)).samples, expect);
  const auto bits = [](float f) {
    std::uint32_t u;
    std::memcpy(&u, &f, sizeof u);
    return u;
  };
  const std::string f32 = bytes_of({bits(100 / 32768.f), bits(-200 / 32768.f), bits(0.5f)}, 4);
  EXPECT_EQ(read_wav(wav_file("osm-f32.wav", 3, 0, 32, f32)).samples, expect);
  EXPECT_EQ(read_wav(wav_file("osm-ext-f32.wav", 0xFFFE, 3, 32, f32)).samples, expect);
  try {
    read_wav(wav_file("osm-alaw.wav", 0xFFFE, 6, 8, "abc"));
    ADD_FAILURE() << "A-law read as PCM";
  } catch (const SpeechError& e) {
    EXPECT_NE(std::string(e.what()).find("neither PCM nor IEEE float (format 65534, sub-format 6)"),
              std::string::npos)
        << e.what();
  }
}

// 8 kHz audio holds nothing above 4 kHz, where the 16 kHz model listens: refused with the rate
// it needs, not decoded wrongly.
TEST(Recognizer, AudioBelowTheModelsRateIsRefusedSayingTheRateItNeeds) {
  const std::string path = ::testing::TempDir() + "osm-speech-8k.wav";
  write_wav(path, Audio{8000, std::vector<std::int16_t>(8000, 0)});
  auto ears = trisk_recognizer(kLanguage);
  try {
    ears->decode_file(path);
    ADD_FAILURE() << "8 kHz audio was decoded";
  } catch (const SpeechError& e) {
    EXPECT_EQ(
        std::string(e.what()).rfind(path + ": a sample rate of 8000 a second is too low to "
                                           "be heard well: the recognizer needs at least 16000",
                                    0),
        0u)
        << e.what();
  }
  write_wav(path, Audio{22050, std::vector<std::int16_t>(22050, 0)});
  EXPECT_EQ(ears->decode_file(path), "");  // silence, at a rate it resamples
}

TEST(Audio, ResamplingKeepsATonesPitchAndLoudness) {
  Audio a{22050, {}};
  for (int i = 0; i < 22050; ++i)
    a.samples.push_back(static_cast<std::int16_t>(10000 * std::sin(2 * M_PI * 1000 * i / 22050.0)));
  const Audio b = resample(a, 16000);
  ASSERT_EQ(b.rate, 16000);
  ASSERT_EQ(b.samples.size(), 16000u);
  double worst = 0;
  for (std::size_t i = 100; i + 100 < b.samples.size(); ++i) {
    worst =
        std::max(worst, std::abs(10000 * std::sin(2 * M_PI * 1000 * i / 16000.0) - b.samples[i]));
  }
  EXPECT_LT(worst, 20.0);  // of 10 000
  // and a tone above the new Nyquist frequency (9 kHz) is filtered out, not folded down
  Audio high{22050, {}};
  for (int i = 0; i < 22050; ++i)
    high.samples.push_back(
        static_cast<std::int16_t>(10000 * std::sin(2 * M_PI * 9000 * i / 22050.0)));
  const Audio c = resample(high, 16000);
  int loudest = 0;
  for (std::size_t i = 100; i + 100 < c.samples.size(); ++i)
    loudest = std::max(loudest, std::abs(int{c.samples[i]}));
  EXPECT_LT(loudest, 500);
}

// Every say event of the Token Test scenarios.
std::vector<std::string> token_test_utterances() {
  std::vector<std::string> files;
  for (const auto& f :
       std::filesystem::directory_iterator(std::string(OSM_SOURCE_DIR) + "/scenarios/token_test"))
    if (f.path().extension() == ".yaml") files.push_back(f.path().string());
  std::sort(files.begin(), files.end());
  std::vector<std::string> texts;
  for (const std::string& f : files) {
    for (const sim::Event& e : sim::load_scenario(f).events)
      if (e.kind == sim::Event::Kind::Say) texts.push_back(e.text);
  }
  return texts;
}

TEST(SpeechClosedLoop, AtLeast95PercentOfTheTokenTestIsHeardWordForWord) {
  const std::vector<std::string> texts = token_test_utterances();
  ASSERT_GE(texts.size(), 60u);
  Synthesizer voice;
  auto ears = trisk_recognizer(kLanguage);
  const ClosedLoop loop = closed_loop(voice, *ears, texts);
  std::size_t missed = 0;
  for (const Trial& t : loop.trials) {
    if (t.exact()) continue;
    ++missed;
    std::printf("missed: said \"%s\", heard \"%s\"\n", t.said.c_str(), t.heard.c_str());
  }
  const double share = static_cast<double>(loop.exact()) / static_cast<double>(texts.size());
  std::printf("%zu of %zu utterances heard exactly (%.1f %%)\n", loop.exact(), texts.size(),
              100 * share);
  EXPECT_GE(share, 0.95);
}

// One request, synthesized and decoded: heard word for word, and the same every time (the
// sanitizer build's sample of the closed loop above). Its own suite, so that it runs after the
// closed loop: espeak-ng keeps state between utterances, even across a new Synthesizer, and an
// utterance spoken first made the loop's audio differ (71 of 76 heard exactly, not 73). It is
// the process's second Synthesizer: when each started espeak-ng anew, the second hung.
TEST(SpeechOneRequest, IsHeardWordForWordTheSameEveryTime) {
  Synthesizer voice;
  auto ears = trisk_recognizer(kLanguage);
  const Audio said = voice.speak("touch the small yellow circle and the large white square");
  const std::string heard = ears->decode(said);
  EXPECT_EQ(heard, "touch the small yellow circle and the large white square");
  EXPECT_EQ(ears->decode(said), heard);
}

}  // namespace
}  // namespace osm::hal::speech
