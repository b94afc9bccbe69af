// Understanding Trisk's utterances (behaviors/understanding.hpp, thesis §3.5.2, §5.2.1–5.2.2):
// every sequencing form gives its requests in the order meant, every correction form what it
// replaces, places their relation and landmark, and what cannot be done a reply.
#include <gtest/gtest.h>

#include "behaviors/understanding.hpp"
#include "tests/trisk_language.hpp"

namespace osm::behaviors {
namespace {

const Parser& trisk() { return test::trisk_parser(); }

// "Fragment(phrase, phrase)" for each request, and the reply, if any.
std::vector<std::string> requests(const std::string& utterance) {
  const ParseResult r = trisk().parse(utterance);
  if (!r.ok()) return {"unparsed: " + r.message};
  const Understood u = understand(*r.tree);
  std::vector<std::string> out;
  for (const Request& q : u.sequence) {
    std::string s = q.fragment + "(";
    for (std::size_t i = 0; i < q.objects.size(); ++i) s += (i ? ", " : "") + q.objects[i].text;
    if (!q.place.empty()) s += ", " + q.place + (q.landmark ? " " + q.landmark->text : "");
    if (q.other) s += " and " + q.other->text;
    if (q.distance > 0) s += ", " + std::to_string(static_cast<int>(q.distance * 100 + 0.5)) + " cm";
    if (q.angle != 0) s += ", " + std::to_string(static_cast<int>(q.angle)) + " deg";
    out.push_back(s + ")");
  }
  if (u.correction) out.push_back("correct to " + u.correction->text);
  if (!u.reply.empty()) out.push_back("reply: " + u.reply);
  if (u.stop) out.push_back("stop");
  if (u.condition) out.push_back("if " + u.condition->text);
  if (!u.note.empty()) out.push_back("say: " + u.note);
  for (const Phrase& c : u.choices) out.push_back("or " + c.text);
  if (u.negated) out.push_back("not");
  if (u.ability) out.push_back("can you?");
  if (u.repeat) out.push_back("again");
  for (const Phrase& p : u.objects_alone) out.push_back("alone: " + p.text);
  if (u.question) out.push_back("question");
  return out;
}

using V = std::vector<std::string>;

TEST(Understanding, DirectivesAndDescriptions) {
  EXPECT_EQ(requests("touch the red block"), V{"Tap(the red block)"});
  EXPECT_EQ(requests("please pick up the green ball"), V{"PickUp(the green ball)"});
  EXPECT_EQ(requests("group the green block and the red apple"),
            V{"Group(the green block, the red apple)"});
  EXPECT_EQ(requests("the red apple is heavy"), V{"SetHeavy(the red apple)"});
  EXPECT_EQ(requests("group the red ball"), V{"reply: I can group 2 things at a time"});
}

TEST(Understanding, EverySequencingFormGivesTheOrderMeant) {
  const V red_then_green = {"Tap(the red block)", "Tap(the green block)"};
  EXPECT_EQ(requests("touch the red block and the green block"), red_then_green);
  EXPECT_EQ(requests("touch the red block and then the green block"), red_then_green);
  EXPECT_EQ(requests("touch the red block then the green block"), red_then_green);
  EXPECT_EQ(requests("touch the red block and then touch the green block"), red_then_green);
  EXPECT_EQ(requests("touch the red block then touch the green block"), red_then_green);
  EXPECT_EQ(requests("first touch the red block then touch the green block"), red_then_green);
  EXPECT_EQ(requests("first touch the red block and then touch the green block"), red_then_green);
  EXPECT_EQ(requests("before touching the green block, touch the red block"), red_then_green);
  EXPECT_EQ(requests("touch the green block after touching the red block"), red_then_green);
  EXPECT_EQ(requests("after touching the red block, touch the green block"), red_then_green);
  EXPECT_EQ(requests("touch the red block before touching the green block"), red_then_green);
  EXPECT_EQ(requests("after picking up the red block, touch the green block"),
            (V{"PickUp(the red block)", "Tap(the green block)"}));
  EXPECT_EQ(requests("pick up the red block and then touch the green block"),
            (V{"PickUp(the red block)", "Tap(the green block)"}));
}

// The Token Test's Part V forms (grammar.cfg): what each asks for, and what the robot says.
TEST(Understanding, TheTokenTestsPartVForms) {
  for (const char* halt : {"stop", "wait", "never mind", "stop please"}) {
    EXPECT_EQ(requests(halt), V{"stop"}) << halt;
  }
  EXPECT_EQ(requests("if there is a black circle, pick up the red square"),
            (V{"PickUp(the red square)", "if a black circle"}));
  EXPECT_EQ(requests("pick up the blue circle or the red rectangle"),
            (V{"PickUp(the blue circle)", "or the blue circle", "or the red rectangle"}));
  EXPECT_EQ(requests("group the blue circle or the red square"),
            V{"reply: I can't group one thing or another"});
  EXPECT_EQ(requests("instead of the white square, pick up the yellow circle"),
            V{"PickUp(the yellow circle)"});
  EXPECT_EQ(requests("pick up the yellow circle instead of the white square"),
            V{"PickUp(the yellow circle)"});
  EXPECT_EQ(requests("together with the yellow circle, pick up the blue circle"),
            (V{"PickUp(the yellow circle)", "PickUp(the blue circle)",
               "say: I have one hand: the yellow circle first, then the blue circle"}));
  EXPECT_EQ(requests("touch the blue circle together with the red square"),
            (V{"Tap(the blue circle)", "Tap(the red square)"}));
  EXPECT_EQ(requests("touch the white circle without using your right hand"),
            V{"reply: I have only one hand, my right one: I can't do that without it"});
  EXPECT_EQ(requests("touch the red rectangle"), V{"Tap(the red rectangle)"});
  EXPECT_EQ(requests("touch the blue circle with the red square"),
            V{"TouchWith(the red square, on the blue circle)"});
  EXPECT_EQ(requests("touch with the blue circle the red square"),
            V{"TouchWith(the blue circle, on the red square)"});
  EXPECT_EQ(requests("put the blue circle under the white square"),
            V{"Move(the blue circle, under the white square)"});
  EXPECT_EQ(requests("put the green square away from the yellow square"),
            V{"Move(the green square, away_from the yellow square)"});
  EXPECT_EQ(requests("put the red circle between the yellow square and the green square"),
            V{"Move(the red circle, between the yellow square and the green square)"});
}

// Plurals, exceptions and manners: what is asked of every object a plural fits.
TEST(Understanding, PluralsExceptionsAndManners) {
  const ParseResult r = trisk().parse("pick up the squares, except the yellow one");
  ASSERT_TRUE(r.ok()) << r.message;
  const Understood u = understand(*r.tree);
  ASSERT_EQ(u.sequence.size(), 1u);
  EXPECT_TRUE(u.sequence[0].objects[0].plural);
  ASSERT_EQ(u.sequence[0].except.size(), 1u);
  EXPECT_EQ(u.sequence[0].except[0].text, "the yellow square");  // "one": a square
  EXPECT_EQ(requests("except for the green one, touch the circles"), V{"Tap(the circles)"});
  EXPECT_EQ(requests("touch all the circles"), V{"Tap(all the circles)"});
  EXPECT_EQ(requests("touch the red block except the green one"), V{"Tap(the red block)"});
  EXPECT_EQ(requests("group the squares and the circles"),
            V{"reply: I can group only things I can tell apart, one by one"});
  const ParseResult m = trisk().parse("touch the squares slowly and the circles quickly");
  ASSERT_TRUE(m.ok()) << m.message;
  const Understood mu = understand(*m.tree);
  ASSERT_EQ(mu.sequence.size(), 2u);
  EXPECT_EQ(mu.sequence[0].manner, "slow");
  EXPECT_EQ(mu.sequence[1].manner, "quick");
  EXPECT_TRUE(mu.sequence[0].objects[0].plural && mu.sequence[1].objects[0].plural);
}

TEST(Understanding, EveryCorrectionFormSaysWhatItReplaces) {
  EXPECT_EQ(requests("touch the blue block... no, the red block"), V{"Tap(the red block)"});
  EXPECT_EQ(requests("no, the red block"), V{"correct to the red block"});
  EXPECT_EQ(requests("move the red block to the left... no, to the right"),
            V{"Move(the red block, right)"});
  const ParseResult later = trisk().parse("no, to the right");
  ASSERT_TRUE(later.ok()) << later.message;
  const Understood u = understand(*later.tree);
  ASSERT_NE(u.corrected_place, nullptr);
  Request r{"Move", {}};
  read_place(*u.corrected_place, r);
  EXPECT_EQ(r.place, "right");
  EXPECT_FALSE(r.landmark);
}

TEST(Understanding, PlacesNameTheirRelationAndLandmark) {
  EXPECT_EQ(requests("move the green block to the left of the red block"),
            V{"Move(the green block, left_of the red block)"});
  EXPECT_EQ(requests("put the green block behind the red block"),
            V{"Move(the green block, behind the red block)"});
  EXPECT_EQ(requests("put the green block in front of the red block"),
            V{"Move(the green block, in_front_of the red block)"});
  EXPECT_EQ(requests("put the green block next to the red block"),
            V{"Move(the green block, beside the red block)"});
  EXPECT_EQ(requests("put the green block on the red block"),
            V{"Move(the green block, on the red block)"});
  EXPECT_EQ(requests("put the green block on top of the red block"),
            V{"Move(the green block, on the red block)"});
  EXPECT_EQ(requests("move the green block to the right"), V{"Move(the green block, right)"});
  EXPECT_EQ(requests("move the green block"), V{"reply: where should I move it?"});
  EXPECT_EQ(requests("touch the green block to the left"),
            V{"reply: I can't touch something somewhere"});
  // (but a place in the noun phrase says which one: "the circle behind the red square")
  EXPECT_EQ(requests("touch the circle behind the red square"),
            V{"Tap(the circle behind the red square)"});
}

}  // namespace
}  // namespace osm::behaviors
