// What noun phrases refer to (behaviors/referents.hpp, thesis §3.5.1), on a belief context laid
// out by hand: orders by size and by place, with ties; places relative to a landmark, and an
// ambiguous landmark settled by the place; ordinals; what a phrase must not be; plurals left to
// right with a count; what was just said left out.
#include <gtest/gtest.h>

#include "behaviors/referents.hpp"
#include "tests/engine/fixtures.hpp"
#include "tests/trisk_language.hpp"

namespace osm::behaviors {
namespace {

struct Referring : ::testing::Test {
  Engine engine;
  Referring() { test::define_coordination(engine); }

  // An object schema with a colour, shape and size, where (x, y, z) and how wide.
  SchemaId object(const std::string& color, const std::string& shape, double x, double y,
                  double width = 0.05, double z = 0.025) {
    const SchemaId s = engine.create_schema(SchemaType::Object, color + " " + shape, "Coord");
    const ProcessId c = engine.belief().schema(s)->coordinator;
    engine.write(c, s, "color", color);
    engine.write(c, s, "shape", shape);
    engine.write(c, s, "size", std::string(width >= 0.043 ? "large" : "small"));
    engine.write(c, s, "visual_width", width);
    engine.write(c, s, "visual_length", width);
    engine.write(c, s, "location", Vector{x, y, z});
    return s;
  }
  Referents refer(const std::string& text, std::vector<SchemaId> excluded = {}) {
    const std::optional<Phrase> p = read_phrase(test::trisk_parser(), text);
    EXPECT_TRUE(p) << text;
    return resolve(engine.belief(), p.value_or(Phrase{}), true, excluded);
  }
};

TEST_F(Referring, AnOrderPicksTheFirstOfWhatThePhraseFits) {
  const SchemaId big = object("white", "cylinder", 0.45, 0.1, 0.06);
  const SchemaId little = object("white", "cylinder", 0.55, -0.1, 0.036);
  const SchemaId square = object("red", "block", 0.4, 0.2);
  EXPECT_EQ(refer("the smaller white circle").referent, little);
  EXPECT_EQ(refer("the larger of the two white circles").referent, big);
  EXPECT_EQ(refer("the leftmost circle").referent, big);
  EXPECT_EQ(refer("the rightmost thing").referent, little);
  EXPECT_EQ(refer("the circle nearest you").referent, big);
  EXPECT_EQ(refer("the circle farthest from you").referent, little);
  EXPECT_EQ(refer("the circle closest to the red square").referent, big);
  EXPECT_EQ(refer("the second circle from the left").referent, little);
  EXPECT_EQ(refer("the leftmost thing").referent, square);
  // Without the order the phrase fits two: it cannot tell which one is meant.
  const Referents two = refer("the white circle");
  EXPECT_TRUE(two.ambiguous);
  EXPECT_EQ(two.fit.size(), 2u);
}

TEST_F(Referring, TiesInPlaceAreBrokenAndSaidTiesInSizeAreAmbiguous) {
  const SchemaId near = object("red", "cylinder", 0.40, 0.1);
  object("blue", "cylinder", 0.56, 0.1);  // as far left as the red one, farther away
  object("green", "cylinder", 0.48, -0.2);
  const Referents left = refer("the leftmost circle");
  EXPECT_EQ(left.referent, near);
  EXPECT_TRUE(left.tied);
  const Referents big = refer("the bigger circle");  // all three as large
  EXPECT_EQ(big.referent, kNoSchema);
  EXPECT_TRUE(big.ambiguous);
}

TEST_F(Referring, APlaceInThePhraseIsOnThatSideOfTheLandmark) {
  const SchemaId landmark = object("red", "block", 0.48, 0.0);
  const SchemaId behind = object("blue", "cylinder", 0.56, 0.01);
  const SchemaId left = object("green", "cylinder", 0.48, 0.08);
  object("white", "cylinder", 0.40, -0.02);
  EXPECT_EQ(refer("the circle behind the red square").referent, behind);
  EXPECT_EQ(refer("the circle to the left of the red square").referent, left);
  EXPECT_EQ(refer("the circle that is to the left of the red square").referent, left);
  EXPECT_EQ(refer("the circle behind the yellow square").referent, kNoSchema);
  EXPECT_TRUE(refer("the circle behind the yellow square").no_landmark);
  (void)landmark;
}

TEST_F(Referring, AnAmbiguousLandmarkIsTheOneTheRelationFits) {
  object("green", "block", 0.48, 0.0);
  object("green", "cylinder", 0.48, 0.2);
  const SchemaId top = object("white", "cylinder", 0.48, 0.0, 0.06, 0.065);  // on the square
  EXPECT_EQ(refer("the white token on top of the green one").referent, top);
}

TEST_F(Referring, WhatItMustNotBeAndWhatWasJustSaidAreLeftOut) {
  const SchemaId red = object("red", "cylinder", 0.45, 0.1);
  const SchemaId blue = object("blue", "cylinder", 0.45, -0.1);
  EXPECT_EQ(refer("a circle that is not red").referent, blue);
  EXPECT_EQ(refer("the circle that isn't blue").referent, red);
  EXPECT_EQ(refer("the circle", {red}).referent, blue);  // "the other circle"
  const Referents every = refer("every circle");
  EXPECT_EQ(every.fit, (std::vector<SchemaId>{red, blue}));  // from the robot's left
  EXPECT_EQ(refer("two circles").fit.size(), 2u);
}

}  // namespace
}  // namespace osm::behaviors
