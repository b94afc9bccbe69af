// Understanding Trisk's utterances (behaviors/understanding.hpp, thesis §3.5.2, §5.2.1–5.2.2):
// every sequencing form gives its requests in the order meant, every correction form what it
// replaces, places their relation and landmark, and what cannot be done a reply; and the ways
// people word requests — politeness, other verbs, restatements, orders and places in the noun
// phrase, lists, pointing back, negation, questions, pushes, turns and piles — each the request
// meant.
#include <gtest/gtest.h>

#include "behaviors/class_names.hpp"
#include "behaviors/spelling.hpp"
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
    if (q.distance > 0)
      s += ", " + std::to_string(static_cast<int>(q.distance * 100 + 0.5)) + " cm";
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
  // (with the order words that turn the clauses round, and a clause that names only an object)
  for (const char* said :
       {"touch the red block and the green block", "touch the red block and then the green block",
        "touch the red block then the green block",
        "touch the red block and then touch the green block",
        "touch the red block then touch the green block",
        "first touch the red block then touch the green block",
        "first touch the red block and then touch the green block",
        "before touching the green block, touch the red block",
        "touch the green block after touching the red block",
        "after touching the red block, touch the green block",
        "touch the red block before touching the green block",
        "touch the green block after the red block", "touch the red block before the green block",
        "before you touch the green block, touch the red block",
        "touch the green block once you've touched the red block",
        "touch the green block, but first touch the red block",
        "don't touch the green block until you've touched the red block",
        "touch the red block, and when you're done with that, touch the green block"}) {
    EXPECT_EQ(requests(said), red_then_green) << said;
  }
  EXPECT_EQ(requests("after picking up the red block, touch the green block"),
            (V{"PickUp(the red block)", "Tap(the green block)"}));
  EXPECT_EQ(requests("pick up the red block and then touch the green block"),
            (V{"PickUp(the red block)", "Tap(the green block)"}));
  // (a clause's requests stay together: the two touched before the green block, as said)
  EXPECT_EQ(requests("touch the green block after touching the red block and the blue block"),
            (V{"Tap(the red block)", "Tap(the blue block)", "Tap(the green block)"}));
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
  // "it" in the act is the one there is
  EXPECT_EQ(requests("if there's a red circle, touch it"),
            (V{"Tap(the red circle)", "if a red circle"}));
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
  Request r{behaviors::kMove, {}};
  read_place(*u.corrected_place, r);
  EXPECT_EQ(r.place, "right");
  EXPECT_FALSE(r.landmark);
  // in one breath: "one" takes the noun it replaces; the last phrase named; a way; a side alone
  // keeps the landmark; the whole request said again; hesitations left out
  EXPECT_EQ(requests("touch the red circle, no wait, the blue one"), V{"Tap(the blue circle)"});
  EXPECT_EQ(requests("touch the small red square, no, the large one"),
            V{"Tap(the large red square)"});
  EXPECT_EQ(requests("touch the red circle and the yellow square, or rather the yellow circle"),
            (V{"Tap(the red circle)", "Tap(the yellow circle)"}));
  EXPECT_EQ(requests("um, touch the white circle, no, not the circle, the white square"),
            V{"Tap(the white square)"});
  EXPECT_EQ(requests("push the blue square left, er, right I mean"),
            V{"Push(the blue square, right)"});
  EXPECT_EQ(requests("put the green circle behind, no, in front of the red square"),
            V{"Move(the green circle, in_front_of the red square)"});
  // ("…, actually, no, in front of it": "it" is the landmark said before)
  EXPECT_EQ(requests("put the blue circle behind the white square, actually, no, in front of it"),
            V{"Move(the blue circle, in_front_of the white square)"});
  EXPECT_EQ(requests("move the yellow circle to the left of the green square, actually make that "
                     "the right"),
            V{"Move(the yellow circle, right_of the green square)"});
  EXPECT_EQ(requests("hand me the red square, scratch that, hand me the blue one"),
            V{"HandMe(the blue square)"});
  Request side{behaviors::kMove, {}};
  side.place = "left_of";
  side.landmark = Phrase{};
  correct_place(*u.corrected_place, side);
  EXPECT_EQ(side.place, "right_of") << "the same landmark, the other side";
  EXPECT_TRUE(side.landmark);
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
  // a wish for where a thing is: "I want X under Y"
  EXPECT_EQ(requests("I want the green block behind the red block"),
            V{"Move(the green block, behind the red block)"});
  EXPECT_EQ(requests("I'd like the green block next to the red block"),
            V{"Move(the green block, beside the red block)"});
  EXPECT_EQ(requests("I want the green block to end up behind the red block"),
            V{"Move(the green block, behind the red block)"});
  EXPECT_EQ(requests("place the green block just behind the red block"),
            V{"Move(the green block, behind the red block)"});
  EXPECT_EQ(requests("stick the green block right on top of the red block"),
            V{"Move(the green block, on the red block)"});
  EXPECT_EQ(requests("put the green block next to the red block, not on top of it"),
            V{"Move(the green block, beside the red block)"});
  EXPECT_EQ(requests("slide the green block back where it was"),
            V{"Push(the green block, where_it_was)"});
  // the place it is to end up in: "so it's next to …"
  EXPECT_EQ(requests("move the green block so it's right next to the red block"),
            V{"Move(the green block, beside the red block)"});
  EXPECT_EQ(requests("move the green block so that it is behind the red block"),
            V{"Move(the green block, behind the red block)"});
  // (but a place in the noun phrase says which one: "the circle behind the red square")
  EXPECT_EQ(requests("touch the circle behind the red square"),
            V{"Tap(the circle behind the red square)"});
}

// Politeness and fillers never change what is asked.
TEST(Understanding, PolitenessAndFillersAreNotTheRequest) {
  for (const char* said : {"could you touch the red circle?",
                           "can you touch the red circle please",
                           "would you touch the red circle",
                           "I want you to touch the red circle",
                           "I'd like you to touch the red circle.",
                           "go ahead and touch the red circle",
                           "now touch the red circle",
                           "okay, touch the red circle",
                           "go touch the red circle",
                           "hey robot, please touch the red circle, thanks",
                           "would you mind touching the red circle?",
                           "if you don't mind, touch the red circle for me",
                           "just touch the red circle now",
                           "do me a favour and touch the red circle",
                           "if it's not too much trouble, touch the red "
                           "circle",
                           "um, would you touch the red circle? thanks",
                           "go on then, touch the red circle",
                           "mind touching the red circle?",
                           "hi there, touch the red circle",
                           "sorry to bother you, but could you touch the red circle?",
                           "could I ask you to touch the red circle",
                           "could I get you to touch the red circle?",
                           "would you be so kind as to touch the red circle",
                           "I was wondering if you could touch the red circle",
                           "give the red circle a tap",
                           "touch only the red circle",
                           "touch the red circle and nothing else",
                           "cheers, touch the red circle",
                           "when you're ready, touch the red circle",
                           "would you be good enough to touch the red circle.",
                           "I'd really appreciate it if you could touch the red circle",
                           "be a pal and touch the red circle, would you?",
                           "whenever you're set, could you touch the red circle? no rush.",
                           "press down on the red circle",
                           "thanks in advance - touch the red circle",
                           "Robot, listen: touch the red circle, please.",
                           "touch the red circle without moving it",
                           "tap on the red circle",
                           "knock on the red circle",
                           "touch the red circle with your finger"}) {
    EXPECT_EQ(requests(said), V{"Tap(the red circle)"}) << said;
  }
  // "can you …?" alone asks whether it can, "can you … please?" asks it to
  EXPECT_EQ(requests("can you lift the white square?"),
            (V{"PickUp(the white square)", "can you?"}));
  EXPECT_EQ(requests("can you lift the white square please?"), V{"PickUp(the white square)"});
}

// Other verbs for the same act, and a particle after the object.
TEST(Understanding, OtherVerbsForTheSameAct) {
  for (const char* said :
       {"grab the red square", "take the red square", "grasp the red square", "get the red square",
        "raise the red square", "pick the red square up", "lift the red square up",
        "seize the red square", "pluck the red square", "scoop up the red square"}) {
    EXPECT_EQ(requests(said), V{"PickUp(the red square)"}) << said;
  }
  for (const char* said :
       {"place the red square on the blue circle",
        "set the red square on the "
        "blue circle",
        "move the red square onto the blue circle", "deposit the red square on the blue circle"}) {
    EXPECT_EQ(requests(said), V{"Move(the red square, on the blue circle)"}) << said;
  }
  EXPECT_EQ(requests("give the red square to me"), V{"HandMe(the red square)"});
  EXPECT_EQ(requests("poke the red square"), V{"Tap(the red square)"});
  EXPECT_EQ(requests("lay a finger on the red square"), V{"Tap(the red square)"});
  EXPECT_EQ(requests("touch just the red square"), V{"Tap(just the red square)"});
  EXPECT_EQ(requests("group them"), V{"Group(them)"});
  EXPECT_EQ(requests("put them together"), V{"Group(them)"});
  EXPECT_EQ(requests("throw the red square"),
            V{"reply: I can't throw things: I can only put them down where you say"});
}

TEST(Understanding, PushesAndTurnsSayWhichWayAndHowFar) {
  EXPECT_EQ(requests("push the red square to the left"), V{"Push(the red square, left)"});
  EXPECT_EQ(requests("slide the red square 10 cm to the right"),
            V{"Push(the red square, right, 10 cm)"});
  EXPECT_EQ(requests("nudge the red square forward a little"),
            V{"Push(the red square, forward, 3 cm)"});
  EXPECT_EQ(requests("shove the red square away from you"), V{"Push(the red square, back)"});
  EXPECT_EQ(requests("move the red square a bit to the left"),
            V{"Push(the red square, left, 3 cm)"});
  EXPECT_EQ(requests("rotate the red square"), V{"Turn(the red square, 45 deg)"});
  EXPECT_EQ(requests("turn the red square a quarter turn clockwise"),
            V{"Turn(the red square, -90 deg)"});
  EXPECT_EQ(requests("spin the red square 30 degrees to the left"),
            V{"Turn(the red square, 30 deg)"});
  EXPECT_EQ(requests("give the red square a quarter turn"), V{"Turn(the red square, 90 deg)"});
  EXPECT_EQ(requests("give the red square a little push to the right"),
            V{"Push(the red square, right, 3 cm)"});
  EXPECT_EQ(requests("push the red square left by about 4 centimeters"),
            V{"Push(the red square, left, 4 cm)"});
  EXPECT_EQ(requests("pull the red square toward you"), V{"Push(the red square, forward)"});
  EXPECT_EQ(requests("push the red square a bit further to the left"),
            V{"Push(the red square, left, 3 cm)"});
  EXPECT_EQ(requests("would you mind sliding the red square to the left?"),
            V{"Push(the red square, left)"});
  EXPECT_EQ(requests("before turning the red square, push the blue circle forward"),
            (V{"Push(the blue circle, forward)", "Turn(the red square, 45 deg)"}));
  EXPECT_EQ(requests("slide the red square over to the right"), V{"Push(the red square, right)"});
  EXPECT_EQ(requests("slide the red square along to the left"), V{"Push(the red square, left)"});
  EXPECT_EQ(requests("nudge the red square just slightly to the right"),
            V{"Push(the red square, right, 3 cm)"});
  EXPECT_EQ(requests("push the red square further away from you"), V{"Push(the red square, back)"});
  EXPECT_EQ(requests("turn the red square anticlockwise through a right angle"),
            V{"Turn(the red square, 90 deg)"});
  EXPECT_EQ(requests("spin the red square round forty five degrees"),
            V{"Turn(the red square, 45 deg)"});
  EXPECT_EQ(requests("spin the red square around"), V{"Turn(the red square, 180 deg)"});
  EXPECT_EQ(requests("turn the red square a bit to the right, maybe ten degrees"),
            V{"Turn(the red square, -10 deg)"});  // ("maybe", a hedge, is left out)
  EXPECT_EQ(requests("nudge the red square to the left a touch"),
            V{"Push(the red square, left, 3 cm)"});
  EXPECT_EQ(requests("push the red square toward you, 5 centimeters or so"),
            V{"Push(the red square, forward, 5 cm)"});
  // "back": the turn before undone (the Language process gives it the angle), or pushed away
  EXPECT_EQ(requests("now turn it back"), V{"Turn(it, back, 45 deg)"});
  EXPECT_EQ(requests("turn it back 30 degrees to the left"), V{"Turn(it, 30 deg)"});
  EXPECT_EQ(requests("push it back"), V{"Push(it, back)"});
  EXPECT_EQ(requests("turn the red square to the right, just thirty degrees"),
            V{"Turn(the red square, -30 deg)"});
  EXPECT_EQ(requests("rotate the red square and then the blue one"),
            (V{"Turn(the red square, 45 deg)", "Turn(the blue square, 45 deg)"}));
  EXPECT_EQ(requests("turn the red square upside down"),
            V{"reply: I can't turn a token upside down: I can only turn it about the vertical"});
}

TEST(Understanding, PilesAreBuiltAndTakenApart) {
  EXPECT_EQ(requests("stack the red square and the blue square"),
            V{"Stack(the red square, the blue square)"});
  EXPECT_EQ(requests("stack the yellow, white and green squares"),
            V{"Stack(the yellow square, the white square, the green square)"});
  EXPECT_EQ(requests("put the green square and the red square on top of each other"),
            V{"Stack(the green square, the red square)"});
  EXPECT_EQ(requests("stack the red square on the blue square"),
            V{"Move(the red square, on the blue square)"});
  const ParseResult off = trisk().parse("take the red square off the blue square");
  ASSERT_TRUE(off.ok()) << off.message;
  const Understood u = understand(*off.tree);
  ASSERT_EQ(u.sequence.size(), 1u);
  EXPECT_EQ(u.sequence[0].fragment, "Unstack");
  EXPECT_EQ(u.sequence[0].objects[0].relation, "on");  // the red square that is on the blue one
  ASSERT_TRUE(u.sequence[0].landmark);
  EXPECT_EQ(u.sequence[0].landmark->text, "the blue square");
  EXPECT_EQ(requests("unstack the squares"), V{"Unstack(the squares)"});
  EXPECT_EQ(requests("unstack them all"), V{"Unstack(them all)"});
  EXPECT_EQ(requests("unstack everything"), V{"Unstack(everything)"});
  EXPECT_EQ(requests("stack the green square with the white square"),
            V{"Stack(the green square, the white square)"});
  EXPECT_EQ(requests("put the small blue square and the big red square into one stack"),
            V{"Stack(the small blue square, the big red square)"});
  EXPECT_EQ(requests("build a pile from the white, yellow and blue squares"),
            V{"Stack(the white square, the yellow square, the blue square)"});
  EXPECT_EQ(requests("take the blue square and the red square off the green square"),
            (V{"Unstack(the blue square)", "Unstack(the red square)"}));
  EXPECT_EQ(requests("get the green square down from the white square"),
            V{"Unstack(the green square)"});
  EXPECT_EQ(requests("stack red square and blue square"), V{"Stack(red square, blue square)"});
  EXPECT_EQ(requests("make a little tower with the green square and the red square"),
            V{"Stack(the green square, the red square)"});
  EXPECT_EQ(requests("pile the red, yellow and blue squares up into one heap"),
            V{"Stack(the red square, the yellow square, the blue square)"});
  EXPECT_EQ(requests("break up the pile"), V{"Unstack(the pile)"});
  EXPECT_EQ(requests("put the red square on the table"), V{"Unstack(the red square)"});
  // both ends said: the landmark one end, the other the other end
  const ParseResult ends = trisk().parse(
      "stack the red circle, the blue circle and the yellow circle, with the blue one at the "
      "bottom and the yellow one on top");
  ASSERT_TRUE(ends.ok()) << ends.message;
  const Understood e = understand(*ends.tree);
  ASSERT_EQ(e.sequence.size(), 1u);
  EXPECT_EQ(e.sequence[0].place, "bottom");
  ASSERT_TRUE(e.sequence[0].landmark && e.sequence[0].other);
  EXPECT_EQ(e.sequence[0].landmark->text, "the blue circle");
  EXPECT_EQ(e.sequence[0].other->text, "the yellow circle");
}

// The noun phrase's own meaning (behaviors/meaning.hpp): restatements add nothing, orders and
// places pick among what it fits, "one" takes the kind of what was said before it.
TEST(Understanding, NounPhrasesRestateOrderAndPlace) {
  const auto phrase = [](const std::string& text) {
    const std::optional<Phrase> p = read_phrase(trisk(), text);
    EXPECT_TRUE(p) << text;
    return p.value_or(Phrase{});
  };
  const std::vector<DescriptionToken> red_circle = {{"color", "red"}, {"shape", "cylinder|ball"}};
  for (const char* same :
       {"the red circle on the table", "the red circle lying on the table",
        "the circle that is red", "the circle which is red", "the red circle token"}) {
    EXPECT_EQ(phrase(same).tokens.size(), 2u) << same;
    EXPECT_TRUE(phrase(same).rank.empty() && phrase(same).relation.empty()) << same;
  }
  EXPECT_EQ(phrase("the smaller white circle").rank, "small");
  EXPECT_EQ(phrase("the white circle that's smaller than the other one").rank, "small");
  EXPECT_EQ(phrase("the circle bigger than the other one").rank, "large");
  EXPECT_EQ(phrase("the circle bigger than the other one").anaphor, Anaphor::None);
  EXPECT_EQ(phrase("the leftmost circle").rank, "left");
  EXPECT_EQ(phrase("the square nearest you").rank, "near");
  EXPECT_EQ(phrase("the second circle from the left").ordinal, 2u);
  EXPECT_EQ(phrase("the square second from the left").ordinal, 2u);
  EXPECT_EQ(phrase("the square second from the left").rank, "left");
  EXPECT_EQ(phrase("whichever square is farthest away from you").rank, "far");
  EXPECT_EQ(phrase("the circle on the far left").rank, "left");
  EXPECT_EQ(phrase("the far right square").rank, "right");
  EXPECT_EQ(phrase("the square on top").rank, "high");
  EXPECT_EQ(phrase("the yellow token which is square").tokens.size(), 2u);
  // a colour and a shape in one relative clause hold at once; two colours name one each
  const auto each = [](const std::string& text) {
    const ParseResult np = trisk().parse(text, "NP");
    EXPECT_TRUE(np.ok()) << text;
    return np.ok() ? each_of(*np.tree) : std::vector<Phrase>{};
  };
  ASSERT_EQ(each("the one that's white and round").size(), 1u);
  EXPECT_EQ(each("the one that's white and round")[0].tokens.size(), 2u);
  ASSERT_EQ(each("the one that's green and square").size(), 1u);
  EXPECT_EQ(each("the one that's green and square")[0].tokens.size(), 2u);
  EXPECT_EQ(each("the circles that are red and white").size(), 2u);
  EXPECT_EQ(each("the circles that are red or white").size(), 2u);
  const Phrase of_the = phrase("the bigger one of the white squares");  // a white square
  EXPECT_EQ(of_the.rank, "large");
  EXPECT_EQ(of_the.tokens.size(), 2u);
  EXPECT_FALSE(of_the.one || of_the.plural);
  EXPECT_FALSE(phrase("any of the small tokens").definite);
  EXPECT_TRUE(phrase("red square").definite);  // said in haste: the one that fits
  EXPECT_EQ(phrase("the round white one").tokens.size(), 2u);
  EXPECT_EQ(phrase("the green coloured circle").tokens.size(), 2u);
  EXPECT_EQ(phrase("the token that's the furthest away from you").rank, "far");
  EXPECT_EQ(phrase("the yellow token that is further from you").rank, "far");
  const Phrase behind = phrase("the circle behind the red square");
  EXPECT_EQ(behind.relation, "behind");
  ASSERT_TRUE(behind.landmark);
  EXPECT_EQ(behind.landmark->text, "the red square");
  EXPECT_EQ(phrase("a circle that is not blue").unless,
            (std::vector<DescriptionToken>{{"color", "blue"}}));
  for (const char* not_large :
       {"the green circle that isn't the big one", "each circle that's not a large one",
        "the circles that aren't large ones"}) {
    EXPECT_EQ(phrase(not_large).unless, (std::vector<DescriptionToken>{{"size", "large"}}))
        << not_large;
  }
  EXPECT_EQ(phrase("the large token that's square and yellow").tokens.size(), 3u);
  EXPECT_EQ(phrase("the other circle").anaphor, Anaphor::Other);
  EXPECT_EQ(phrase("another one").anaphor, Anaphor::Another);
  EXPECT_EQ(phrase("it").anaphor, Anaphor::It);
  EXPECT_EQ(phrase("them").anaphor, Anaphor::Them);
  EXPECT_EQ(phrase("that one").anaphor, Anaphor::It);
  EXPECT_EQ(phrase("the circle you just touched").done, behaviors::kTap);
  EXPECT_TRUE(phrase("the red one").one);
  EXPECT_EQ(inherit(phrase("the blue one"), phrase("the large red circle")).text,
            "the large blue circle");
  EXPECT_EQ(inherit(phrase("the bigger one"), phrase("the little green circle")).text,
            "the bigger green circle");
}

// Lists, sequence words and "one" between them.
TEST(Understanding, ListsAndSequenceWordsKeepTheOrderSaid) {
  const V three = {"Tap(the red circle)", "Tap(the blue square)", "Tap(the green circle)"};
  for (const char* said : {"touch the red circle, the blue square and the green circle",
                           "touch the red circle then the blue square and finally the green circle",
                           "first touch the red circle, second touch the blue square, third touch "
                           "the green circle",
                           "touch the red circle and after that the blue square and then the "
                           "green circle",
                           "first touch the red circle, second the blue square, third the green "
                           "circle"}) {
    EXPECT_EQ(requests(said), three) << said;
  }
  EXPECT_EQ(requests("first, touch the red circle"), V{"Tap(the red circle)"});
  EXPECT_EQ(requests("touch both the red circle and the blue square"),
            (V{"Tap(the red circle)", "Tap(the blue square)"}));
  EXPECT_EQ(requests("touch the red circle first, then the blue square"),
            (V{"Tap(the red circle)", "Tap(the blue square)"}));
  EXPECT_EQ(requests("touch the red circle and then the blue one"),
            (V{"Tap(the red circle)", "Tap(the blue circle)"}));
  EXPECT_EQ(requests("touch the green piece, the square one"), V{"Tap(the green square)"});
  EXPECT_EQ(requests("touch the green thing, the square"), V{"Tap(the green square)"});
  EXPECT_EQ(requests("pick up the yellow piece, the square-shaped one"),
            V{"PickUp(the yellow square shaped)"});
  EXPECT_EQ(requests("touch the red circle, the blue square"),
            (V{"Tap(the red circle)", "Tap(the blue square)"}));
  EXPECT_EQ(
      requests("put the red square on the green one and the blue square on the red one"),
      (V{"Move(the red square, on the green square)", "Move(the blue square, on the red square)"}));
  // the objects first, then the act on "them": one request each, in the order named
  EXPECT_EQ(requests("first the yellow square, then the green circle, touch them in that order"),
            (V{"Tap(the yellow square)", "Tap(the green circle)"}));
  EXPECT_EQ(requests("the red square and the blue square, stack them"),
            V{"Stack(the red square, the blue square)"});
  EXPECT_EQ(requests("the block touch the ball"),
            V{"reply: I don't know what you want done with the block"});
  EXPECT_EQ(requests("push the green circle back, then left"),
            (V{"Push(the green circle, back)", "Push(the green circle, left)"}));
  // several put at one place; the one said to go first; a list in the relative clause
  EXPECT_EQ(requests("put the yellow square and the white circle next to the blue square"),
            (V{"Move(the yellow square, beside the blue square)",
               "Move(the white circle, beside the blue square)"}));
  EXPECT_EQ(requests("touch the red circle and the green circle, but the green one first"),
            (V{"Tap(the green circle)", "Tap(the red circle)"}));
  EXPECT_EQ(requests("would you touch the red circle for me, please, and then touch the blue "
                     "square?"),
            (V{"Tap(the red circle)", "Tap(the blue square)"}));
  EXPECT_EQ(requests("touch the red circle and once that's done the blue square"),
            (V{"Tap(the red circle)", "Tap(the blue square)"}));
  EXPECT_EQ(requests("touch the blue square, but start with the red circle"),
            (V{"Tap(the red circle)", "Tap(the blue square)"}));
  EXPECT_EQ(requests("touch the blue square, but only after you've touched the red circle"),
            (V{"Tap(the red circle)", "Tap(the blue square)"}));
  EXPECT_EQ(requests("touch the circles that are red or white"),
            (V{"Tap(the circles that are red)", "Tap(the circles that are white)"}));
}

// What points back within an utterance is the clause before's object; a pronoun alone, a phrase
// alone and "again" are the Language process's to read from the discourse.
TEST(Understanding, PointingBack) {
  const ParseResult r = trisk().parse("pick up the green circle and put it on the blue square");
  ASSERT_TRUE(r.ok()) << r.message;
  const Understood u = understand(*r.tree);
  ASSERT_EQ(u.sequence.size(), 2u);
  EXPECT_EQ(u.sequence[1].antecedent, (std::vector<int>{0}));
  EXPECT_EQ(requests("touch it again"), V{"Tap(it)"});
  EXPECT_EQ(requests("now the blue one"), V{"alone: the blue one"});
  EXPECT_EQ(requests("do that again"), V{"again"});
  EXPECT_EQ(requests("do it one more time"), V{"again"});
  EXPECT_EQ(requests("tap it once more"), V{"Tap(it)"});
  EXPECT_EQ(requests("do the same with the blue circle"), (V{"again", "alone: the blue circle"}));
}

TEST(Understanding, NegationsSayWhatNotToDo) {
  EXPECT_EQ(requests("don't touch the red circle"), (V{"Tap(the red circle)", "not"}));
  EXPECT_EQ(requests("do not move anything"), (V{"Move()", "not"}));
  EXPECT_EQ(requests("touch neither the red square nor the green circle"),
            (V{"Tap(the red square)", "Tap(the green circle)", "not"}));
  EXPECT_EQ(requests("don't touch the red circle, touch the blue one"), V{"Tap(the blue circle)"});
  EXPECT_EQ(requests("leave the green circle alone and touch the yellow square"),
            V{"Tap(the yellow square)"});
  EXPECT_EQ(requests("touch the green square, but don't pick it up"), V{"Tap(the green square)"});
  EXPECT_EQ(requests("touch the yellow square and leave the green circle be"),
            V{"Tap(the yellow square)"});
  EXPECT_EQ(requests("do not pick anything up"), (V{"PickUp()", "not"}));
  EXPECT_EQ(requests("don't touch any of the small tokens"),
            (V{"Tap(any of the small tokens)", "not"}));
  EXPECT_EQ(requests("wait, don't touch it!"), V{"stop"});
  EXPECT_EQ(requests("actually, never mind"), V{"stop"});
  EXPECT_EQ(requests("no, stop"), V{"stop"});
  // "never mind x, just …": what runs is withdrawn, and the act that follows is done
  EXPECT_EQ(requests("never mind the blue circle, just tap the green square"),
            (V{"Tap(the green square)", "stop"}));
  EXPECT_EQ(requests("forget the blue circle, just tap the green square"),
            (V{"Tap(the green square)", "stop"}));
  // "…, never mind, …": the act before it taken back; at the start, what runs is withdrawn
  EXPECT_EQ(requests("touch the red square, oh never mind, touch the blue circle instead"),
            V{"Tap(the blue circle)"});
  EXPECT_EQ(requests("never mind, tap it"), (V{"Tap(it)", "stop"}));
  EXPECT_EQ(requests("no, scratch that, touch the blue one"), (V{"Tap(the blue one)", "stop"}));
  {  // "… but leave the small one alone": an exception to the act, whatever its verb
    const ParseResult left = trisk().parse("touch the red squares but leave the small one alone");
    ASSERT_TRUE(left.ok()) << left.message;
    const Understood v = understand(*left.tree);
    ASSERT_EQ(v.sequence.size(), 1u);
    ASSERT_EQ(v.sequence[0].except.size(), 1u);
    EXPECT_EQ(v.sequence[0].except[0].text, "the small red square");
  }
  const ParseResult r = trisk().parse("touch the squares, but not the yellow one or the white one");
  ASSERT_TRUE(r.ok()) << r.message;
  const Understood u = understand(*r.tree);
  ASSERT_EQ(u.sequence.size(), 1u);
  ASSERT_EQ(u.sequence[0].except.size(), 2u);
  EXPECT_EQ(u.sequence[0].except[1].text, "the white square");
}

TEST(Understanding, QuestionsAreAnsweredNotActedOn) {
  for (const char* said : {"is there a black square?",
                           "are there any green circles?",
                           "is the red circle big?",
                           "do you see a triangle?",
                           "what did you touch?",
                           "which tokens are red?",
                           "how many circles are there?",
                           "where is the green square?",
                           "is the big green circle bigger than the "
                           "small green circle?",
                           "are all the squares large?",
                           "is the blue circle a big one?",
                           "is anything on top of the green square?",
                           "which one did you just tap?",
                           "what have you touched so far?",
                           "how many circles can you count?",
                           "is the green circle round?",
                           "do you see both a red circle and a white square?",
                           "tell me which circles are yellow",
                           "can you tell me where the yellow square is?",
                           "is there a blue circle somewhere?",
                           "are the red circle and the red square the same colour?",
                           "is the white square the same shape as the white circle?",
                           "are all the circles the same size?",
                           "is the green circle on top of anything?",
                           "does the green square have anything on it?",
                           "what's at the top of the pile?",
                           "which token is at the bottom of the stack?",
                           "what shapes are there?",
                           "are there any piles on the table?",
                           "which tokens are small and white?",
                           "are any of the circles white?",
                           "would you say the green square is big?",
                           "see the yellow square?",
                           "what's blue on the table?",
                           "how many squares have we got?",
                           "can you see a white square and also a red circle?"}) {
    EXPECT_EQ(requests(said), V{"question"}) << said;
  }
}

// A slip of the keyboard: one letter left out, added or changed, or two side by side swapped;
// a three-letter word only by a swap or a letter left out, and never to a word of another first
// letter.
TEST(Spelling, OneSlipIsALetterLeftOutAddedChangedOrTwoSwapped) {
  EXPECT_TRUE(one_slip("sqaure", "square"));   // swapped
  EXPECT_TRUE(one_slip("squre", "square"));    // left out
  EXPECT_TRUE(one_slip("squaare", "square"));  // added
  EXPECT_TRUE(one_slip("sqiare", "square"));   // changed
  EXPECT_FALSE(one_slip("sqrae", "square"));   // two slips
  EXPECT_FALSE(one_slip("square", "square"));
  const Spelling spelling(trisk().lexicon());
  EXPECT_EQ(spelling.known_words_for("cirlce"), std::vector<std::string>{"circle"});
  EXPECT_EQ(spelling.known_words_for("teh"), std::vector<std::string>{"the"});
  EXPECT_EQ(spelling.known_words_for("blu"), std::vector<std::string>{"blue"});
  EXPECT_TRUE(spelling.known_words_for("tge").empty()) << "three letters: no letter changed";
  EXPECT_TRUE(spelling.known_words_for("xircle").empty()) << "the first letter is kept";
  EXPECT_TRUE(spelling.known_words_for("blorb").empty());
}

}  // namespace
}  // namespace osm::behaviors
