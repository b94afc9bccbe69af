// `osm bench language`: what the language perspective costs (thesis §3.5, §4.5.5), with Trisk's
// grammar and lexicon (behaviors/language/).
//
//  us_per_parse_5w, _15w, _40w  tokenising and Earley-parsing an utterance of that many words
//                               ("touch the red block", a sequence, a long conjunction) to its
//                               tree, with the parser's limit raised for the 40-word one
//  us_per_resolution_100        one reference's search among 100 object schemas with colour,
//                               shape and weight categories (the noun phrase read through the
//                               lexicon, every schema's categories compared)
#include <array>
#include <cstdio>
#include <string>

#include "behaviors/meaning.hpp"
#include "behaviors/referents.hpp"
#include "engine/belief/reference.hpp"
#include "engine/core/awaitables.hpp"
#include "engine/core/engine.hpp"
#include "engine/language/parser.hpp"
#include "tools/cli/commands.hpp"
#include "tools/cli/data.hpp"
#include "tools/cli/timing.hpp"

namespace osm::cli {
namespace {

constexpr const char* kUsage =
    "usage: osm bench language [--json]\n"
    "\n"
    "Measures the language perspective with Trisk's grammar and lexicon: parsing utterances\n"
    "of 5, 15 and 40 words, and resolving a noun phrase among 100 object schemas.\n"
    "  --json   print one JSON object instead of a table\n";

const std::string kDir = behaviors_dir() + "/language/";

// Utterances of 5, 15 and 40 words (one token each) that the grammar accepts.
const char* const kUtterance5 = "touch the heavy red block";
const char* const kUtterance15 =
    "please touch the red block and the green ball and then touch the blue cylinder";
std::string utterance40() {
  std::string u = "touch the red block";
  for (int i = 0; i < 9; ++i) u += " and the green ball";
  return u;
}

double parse_us(const Parser& parser, const std::string& text) {
  if (!parser.parse(text).ok()) {
    std::fprintf(stderr, "osm bench language: not parsed: %s\n", text.c_str());
    return -1;
  }
  constexpr int kParses = 300;
  std::size_t sink = 0;
  const double us = best_of(5, [&] {
    const auto start = Clock::now();
    for (int i = 0; i < kParses; ++i) sink += parser.parse(text).tree->children.size();
    return elapsed_ns(start) / kParses / 1000.0;
  });
  if (sink == 0) std::puts("");  // keep the parses observable
  return us;
}

Behavior Idle(ProcessRef) {
  for (;;) co_await next_tick();
}

double resolution_us(const Parser& parser) {
  Engine engine;
  engine.define({.name = "Coord",
                 .kind = ProcessKind::Coordination,
                 .slots = {{"schema", SchemaType::Object}},
                 .function = Idle});
  constexpr const char* kColors[] = {"red", "green", "blue", "yellow", "white"};
  constexpr const char* kShapes[] = {"block", "ball", "cylinder", "apple"};
  for (int i = 0; i < 100; ++i) {
    const SchemaId s = engine.create_schema(SchemaType::Object, "obj", "Coord");
    const ProcessId coord = engine.belief().schema(s)->coordinator;
    engine.write(coord, s, behaviors::kColor.name, std::string(kColors[i % 5]));
    engine.write(coord, s, behaviors::kShape.name, std::string(kShapes[(i / 5) % 4]));
    engine.write(coord, s, behaviors::kWeight.name, std::string(i == 52 ? "heavy" : "light"));
  }
  constexpr int kSearches = 1000;
  SchemaId sink = 0;
  const double us = best_of(5, [&] {
    const auto start = Clock::now();
    for (int i = 0; i < kSearches; ++i) {
      const auto np = behaviors::read_phrase(parser, "the heavy blue cylinder");
      sink += behaviors::resolve(engine.belief(), *np, false).referent;
    }
    return elapsed_ns(start) / kSearches / 1000.0;
  });
  if (sink == 0) std::puts("");
  return us;
}

}  // namespace

int bench_language(std::span<const std::string_view> args) {
  bool json = false;
  if (const int status = parse_bench_args(args, "language", kUsage, json); status >= 0) {
    return status;
  }
  try {
    const Parser parser(Grammar::load(kDir + "grammar.cfg"), Lexicon::load(kDir + "lexicon.txt"),
                        ParserConfig{.max_words = 64});
    const double p5 = parse_us(parser, kUtterance5), p15 = parse_us(parser, kUtterance15),
                 p40 = parse_us(parser, utterance40());
    const double r100 = resolution_us(parser);
    if (p5 < 0 || p15 < 0 || p40 < 0) return 1;
    if (json) {
      std::printf(
          "{\"us_per_parse_5w\":%.2f,\"us_per_parse_15w\":%.2f,\"us_per_parse_40w\":%.2f,"
          "\"us_per_resolution_100\":%.2f}\n",
          p5, p15, p40, r100);
    } else {
      std::printf("parse, 5 words                     %10.2f us\n", p5);
      std::printf("parse, 15 words                    %10.2f us\n", p15);
      std::printf("parse, 40 words                    %10.2f us\n", p40);
      std::printf("resolution among 100 schemas       %10.2f us\n", r100);
    }
    return 0;
  } catch (const LanguageError& e) {
    std::fprintf(stderr, "osm bench language: %s\n", e.what());
    return 2;
  }
}

}  // namespace osm::cli
