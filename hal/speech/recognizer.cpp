// Speech in with pocketsphinx — see recognizer.hpp.
#include "hal/speech/recognizer.hpp"

#include <pocketsphinx.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "engine/base/output_file.hpp"
#include "engine/language/grammar.hpp"
#include "engine/language/lexicon.hpp"

namespace osm::hal::speech {
namespace {

// A private temporary folder with the grammar and the dictionary, for the decoder to read at
// its start; removed when it has.
struct GrammarFiles {
  std::filesystem::path dir;
  explicit GrammarFiles(const RecognizerGrammar& g) {
    // mkdtemp replaces the six X's with a unique name
    std::string pattern = (std::filesystem::temp_directory_path() / "osm-asr-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr)
      throw SpeechError("cannot make a temporary folder for the recognizer");
    dir = pattern;
    try {
      write_whole(dir / "osm.gram", g.jsgf);
      write_whole(dir / "osm.dict", g.dictionary);
    } catch (const RuntimeError& e) {
      std::error_code ignored;
      std::filesystem::remove_all(dir, ignored);
      throw SpeechError(std::string("the recognizer's grammar: ") + e.what());
    }
  }
  ~GrammarFiles() {
    std::error_code ignored;
    std::filesystem::remove_all(dir, ignored);
  }
};

}  // namespace

Recognizer::Recognizer(const RecognizerGrammar& grammar, const RecognizerModel& model) {
  if (!std::filesystem::exists(model.acoustic + "/mdef")) {
    throw SpeechError(
        model.acoustic +
        ": no acoustic model (Debian's pocketsphinx-en-us; tools/setup.sh installs it)");
  }
  const GrammarFiles files(grammar);
  const std::string jsgf = (files.dir / "osm.gram").string(),
                    dict = (files.dir / "osm.dict").string();
  const std::string lw = std::to_string(model.language_weight),
                    wip = std::to_string(model.word_insertion),
                    pip = std::to_string(model.phone_insertion);
  cmd_ln_t* config = cmd_ln_init(nullptr, ps_args(), TRUE, "-hmm", model.acoustic.c_str(), "-jsgf",
                                 jsgf.c_str(), "-dict", dict.c_str(), "-lw", lw.c_str(), "-wip",
                                 wip.c_str(), "-pip", pip.c_str(), "-remove_noise",
                                 model.remove_noise ? "yes" : "no", "-logfn", "/dev/null", nullptr);
  if (config == nullptr) throw SpeechError("pocketsphinx refused its configuration");
  config_ = config;
  decoder_ = ps_init(config);
  if (decoder_ == nullptr) {
    cmd_ln_free_r(config);
    throw SpeechError("pocketsphinx could not start with the grammar made from the parser's");
  }
}

Recognizer::~Recognizer() {
  ps_free(decoder_);
  cmd_ln_free_r(static_cast<cmd_ln_t*>(config_));
}

std::string Recognizer::decode(const Audio& utterance) {
  if (utterance.rate < kModelRate) {
    throw SpeechError("a sample rate of " + std::to_string(utterance.rate) +
                      " a second is too low to be heard well: the recognizer needs at least " +
                      std::to_string(kModelRate) + " (its acoustic model was trained on " +
                      "speech up to 8 kHz, and this recording holds sound up to " +
                      std::to_string(utterance.rate / 2) + " Hz only)");
  }
  // 0.3 s of silence either side, as a recording has around the speech (synthesized speech has
  // none, and the decoder's first and last frames need it).
  Audio pcm = resample(utterance, kModelRate);
  pcm.samples.insert(pcm.samples.begin(), 4800, 0);
  pcm.samples.insert(pcm.samples.end(), 4800, 0);
  if (ps_start_utt(decoder_) < 0) throw SpeechError("pocketsphinx: cannot start an utterance");
  ps_process_raw(decoder_, pcm.samples.data(), pcm.samples.size(), FALSE, TRUE);
  ps_end_utt(decoder_);
  std::int32_t score = 0;
  const char* hyp = ps_get_hyp(decoder_, &score);
  return hyp ? hyp : "";
}

std::string Recognizer::decode_file(const std::string& wav) {
  const Audio audio = read_wav(wav);
  try {
    return decode(audio);
  } catch (const SpeechError& e) {
    throw SpeechError(wav + ": " + e.what());
  }
}

std::unique_ptr<Recognizer> trisk_recognizer(const std::string& language,
                                             const RecognizerModel& model) {
  const Grammar grammar = Grammar::load(language + "/spoken.cfg");
  const Lexicon lexicon = Lexicon::load(language + "/lexicon.txt");
  return std::make_unique<Recognizer>(
      recognizer_grammar(grammar, lexicon, {language + "/pronunciations.dict", model.cmudict}),
      model);
}

}  // namespace osm::hal::speech
