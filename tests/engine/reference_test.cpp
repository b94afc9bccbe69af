// Matching a noun phrase to its referent (engine/reference.hpp, thesis §3.5.1): the
// description tokens read through the lexicon; a full match, a contradiction, a definite
// phrase with two equal matches, an indefinite one, partial matches once the time to look
// is up, and a word that admits alternative values.
#include <gtest/gtest.h>

#include <array>

#include "engine/reference.hpp"
#include "fixtures.hpp"

namespace osm {
namespace {

const std::array<std::string, 3> kFields = {"color", "shape", "weight"};

struct References : ::testing::Test {
  Engine engine;
  Lexicon lexicon = Lexicon::parse(
      "the : Det definite=yes\na : Det definite=no\nred : Color color=red\n"
      "green : Color color=green\nblock : Shape shape=block\nball : Shape shape=ball\n"
      "heavy : Weight weight=heavy\nthing : Thing\ncircle : Shape shape=cylinder|ball\n",
      "lexicon.txt");
  References() { test::define_coordination(engine); }

  SchemaId object(std::vector<std::pair<std::string, std::string>> attributes) {
    const SchemaId s = engine.create_schema(SchemaType::Object, "obj", "Coord");
    for (const auto& [field, value] : attributes) {
      engine.write(engine.belief().schema(s)->coordinator, s, field, value);
    }
    return s;
  }
  ReferentSearch find(const std::string& phrase, bool settle = false) {
    const NounPhrase np = read_noun_phrase(lexicon, phrase, kFields);
    return find_referent(engine.belief(), np.tokens, np.definite, settle);
  }
};

TEST_F(References, NounPhraseTokensComeFromTheLexicon) {
  const NounPhrase np = read_noun_phrase(lexicon, "the heavy red block", kFields);
  EXPECT_TRUE(np.definite);
  EXPECT_EQ(np.tokens, (std::vector<DescriptionToken>{
                           {"weight", "heavy"}, {"color", "red"}, {"shape", "block"}}));
  EXPECT_FALSE(read_noun_phrase(lexicon, "a ball", kFields).definite);
}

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
