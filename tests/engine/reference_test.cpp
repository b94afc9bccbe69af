// Matching a noun phrase's description tokens to its referent (engine/belief/reference.hpp, thesis
// §3.5.1): a full match, a contradiction, a definite phrase with two equal matches, an
// indefinite one, partial matches once the time to look is up, and a token that admits
// alternative values. (Reading the tokens from words is the grammar's: tests/behaviors.)
#include <gtest/gtest.h>

#include <array>
#include <map>
#include <sstream>

#include "engine/belief/reference.hpp"
#include "fixtures.hpp"

namespace osm {
namespace {

struct References : ::testing::Test {
  Engine engine;
  References() { test::define_coordination(engine); }

  SchemaId object(std::vector<std::pair<std::string, std::string>> attributes) {
    const SchemaId s = engine.create_schema(SchemaType::Object, "obj", "Coord");
    for (const auto& [field, value] : attributes) {
      engine.write(engine.belief().schema(s)->coordinator, s, field, value);
    }
    return s;
  }
  // "the heavy red block": its words' tokens, and whether it is definite ("the"; "a" is not).
  ReferentSearch find(const std::string& phrase, bool settle = false) {
    static const std::map<std::string, DescriptionToken> kWords = {
        {"red", {"color", "red"}},      {"green", {"color", "green"}},
        {"block", {"shape", "block"}},  {"ball", {"shape", "ball"}},
        {"heavy", {"weight", "heavy"}}, {"circle", {"shape", "cylinder|ball"}}};
    std::vector<DescriptionToken> tokens;
    std::istringstream words(phrase);
    std::string determiner;
    words >> determiner;
    for (std::string w; words >> w;) {
      if (const auto it = kWords.find(w); it != kWords.end()) tokens.push_back(it->second);
    }
    return find_referent(engine.belief(), tokens, determiner == "the", settle);
  }
};

TEST_F(References, TheFullMatchThatNothingContradictsIsTheReferent) {
  const SchemaId red_ball = object({{"color", "red"}, {"shape", "ball"}});
  const SchemaId red_block = object({{"color", "red"}, {"shape", "block"}});
  object({{"color", "green"}, {"shape", "block"}});
  EXPECT_EQ(find("the red block").referent, red_block);
  EXPECT_EQ(find("the red ball").referent, red_ball);
  EXPECT_EQ(find("the green ball").referent, kNoSchema);  // every candidate is contradicted
  // Two red things: "the red thing" is ambiguous, "a red thing" takes the first.
  const ReferentSearch both = find("the red thing");
  EXPECT_EQ(both.referent, kNoSchema);
  EXPECT_TRUE(both.ambiguous);
  EXPECT_EQ(find("a red thing").referent, red_ball);
}

TEST_F(References, APartialMatchWillDoOnlyOnceTheTimeToLookIsUp) {
  const SchemaId unweighed = object({{"color", "red"}, {"shape", "block"}});
  object({{"color", "green"}, {"shape", "block"}, {"weight", "light"}});
  EXPECT_EQ(find("the heavy red block").referent, kNoSchema);  // weight unknown: keep looking
  EXPECT_EQ(find("the heavy red block", true).referent, unweighed);
  EXPECT_EQ(find("the heavy block", true).referent, unweighed);  // the light one contradicts
  EXPECT_EQ(find("the heavy ball", true).referent, kNoSchema);   // nothing confirms anything
}

// "circle" admits either round silhouette the recognizer may name, and nothing else.
TEST_F(References, AWordWithAlternativesIsConfirmedByAnyOfThem) {
  const SchemaId disc = object({{"color", "red"}, {"shape", "cylinder"}});
  const SchemaId round = object({{"color", "green"}, {"shape", "ball"}});
  object({{"color", "green"}, {"shape", "block"}});
  EXPECT_EQ(find("the red circle").referent, disc);
  EXPECT_EQ(find("the green circle").referent, round);
  EXPECT_TRUE(find("the circle").ambiguous);
  const DescriptionToken circle{"shape", "cylinder|ball"};
  EXPECT_TRUE(circle.admits("ball"));
  EXPECT_FALSE(circle.admits("block"));
  EXPECT_FALSE(circle.admits("cyl"));
  EXPECT_FALSE(circle.admits("cylinder|ball"));
}

}  // namespace
}  // namespace osm
