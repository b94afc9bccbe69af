// The Trisk language processes (behaviors/language.cpp, thesis §3.5): what the robot says back
// to utterances it cannot act on — an unknown word, an ungrammatical utterance, a verb with the
// wrong number of things — and that none of them requests anything; and a noun phrase that
// matches no object fails its request with the robot saying so, while one that matches is
// resolved to its object.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "trisk_world.hpp"

namespace osm::behaviors {
namespace {

struct Language : TriskWorld {
  void SetUp() override {
    body.scene().add_object({.id = "red_ball",
                             .shape = sim::Shape::Sphere,
                             .size = {0.03, 0, 0},
                             .color = "red",
                             .mass = 0.05,
                             .at = {0.45, 0.15}});
    engine.trace().keep_text(true);
    start({"social"});
    run(2.0);  // the ball becomes an object schema
  }
  // What the robot says within `seconds` after `utterance`.
  std::vector<std::string> reply(const std::string& utterance, double seconds = 3.0) {
    const std::size_t before = body.speech().spoken().size();
    body.speech().hear(utterance);
    run(seconds);
    const auto& all = body.speech().spoken();
    return {all.begin() + static_cast<std::ptrdiff_t>(before), all.end()};
  }
  std::size_t count(const std::string& event) const {
    const std::string& t = engine.trace().text();
    std::size_t n = 0;
    for (std::size_t at = t.find(event); at != std::string::npos; at = t.find(event, at + 1)) ++n;
    return n;
  }
};

// Speech output (Language's "say", Speaking's "said"): said once the robot faces the person,
// who it keeps facing `attend_person` after the last thing said.
TEST_F(Language, ItSaysThingsFacingThePerson) {
  auto facing_person = [&] {
    const std::vector<double>& q = body.neck().positions();
    return std::abs(q[0] - hal::kLookAtPerson[0]) < 0.05 &&
           std::abs(q[1] - hal::kLookAtPerson[1]) < 0.05;
  };
  ASSERT_FALSE(facing_person());
  body.speech().hear("blorp");
  run(0.5);
  EXPECT_TRUE(body.speech().spoken().empty()) << "not before it faces the person";
  run(1.7);
  ASSERT_EQ(body.speech().spoken(), std::vector<std::string>{"I don't know the word \"blorp\""});
  EXPECT_TRUE(facing_person());
  const double attend = static_cast<double>(trisk->config.attend_person) * 1e-6;  // s
  run(attend * 0.8);  // (the last thing said was just now)
  EXPECT_TRUE(facing_person()) << "still attending";
  run(attend * 0.2 + 4.0);
  EXPECT_FALSE(facing_person()) << "back to the table";
}

TEST_F(Language, WhatCannotBeActedOnGetsAReplyNamingItAndRequestsNothing) {
  EXPECT_EQ(reply("touch the blorple ball"),
            (std::vector<std::string>{"I know \"touch the ball\" but not the word \"blorple\""}));
  EXPECT_EQ(reply("frobnicate"),
            (std::vector<std::string>{"I don't know the word \"frobnicate\""}));
  EXPECT_EQ(reply("the ball touch"),
            (std::vector<std::string>{"I didn't understand \"the ball touch\": it stops too soon"}));
  EXPECT_EQ(reply("the ball the touch"),
            (std::vector<std::string>{
                "I didn't understand \"the ball the touch\" from \"touch\" on"}));
  EXPECT_EQ(reply("group the red ball"),
            (std::vector<std::string>{"I can group 2 things at a time"}));
  // an unknown word outside the request, with no politeness around it, or a verb unknown
  EXPECT_EQ(
      reply("zibbly touch the red ball"),
      (std::vector<std::string>{"I know \"touch the red ball\" but not the word \"zibbly\""}));
  // (after a pause, with a pronoun: "…, zorp it" may be a request of its own)
  EXPECT_EQ(
      reply("touch the red ball, zorp it"),
      (std::vector<std::string>{"I know \"touch the red ball it\" but not the word \"zorp\""}));
  EXPECT_EQ(
      reply("could you wuzzle the red ball?"),
      (std::vector<std::string>{"I know \"could you the red ball\" but not the word \"wuzzle\""}));
  EXPECT_EQ(count("\"ev\":\"plan.supported\""), 0u);
  EXPECT_EQ(count("\"type\":\"reference\""), 0u);
}

// Words it does not know only in the politeness around a request: the request is made, and the
// robot says what it took it to be.
TEST_F(Language, UnknownWordsAroundARequestAreSaidAndTheRequestIsMade) {
  EXPECT_EQ(reply("pardon me, could you touch the red ball?"),
            (std::vector<std::string>{
                "I take it you mean \"could you touch the red ball\" (I don't know the words "
                "\"pardon\" and \"me\"): okay"}));
  EXPECT_GT(count("\"type\":\"reference\""), 0u) << "the red ball's reference schema";
  // before the request, and after it (a pause before): "at your convenience", "that'd be nice"
  EXPECT_EQ(reply("at your convenience, touch the red ball, that'd be lovely"),
            (std::vector<std::string>{
                "I take it you mean \"touch the red ball\" (I don't know the words \"at\", "
                "\"convenience\", \"that'd\" and \"lovely\"): okay"}));
}

// A word one slip of the keyboard from one it knows is read as that word, and said.
TEST_F(Language, AMisspeltWordIsReadAsTheWordItIsOneSlipFromAndSaid) {
  EXPECT_EQ(reply("tuoch teh red ball"),
            (std::vector<std::string>{
                "I take \"tuoch\" to mean \"touch\" and \"teh\" to mean \"the\": okay"}));
  EXPECT_EQ(count("\"ev\":\"plan.supported\""), 1u);
  // a word no slip away from any it knows is still named, and nothing is asked
  EXPECT_EQ(reply("touch the red blorb"),
            (std::vector<std::string>{"I don't know the word \"blorb\""}));
  EXPECT_EQ(count("\"ev\":\"plan.supported\""), 1u);
  // a slip in a word the lexicon has only inside a longer entry ("to" of "to the right")
  const std::vector<std::string> pushed = reply("push the red ball to the rigth");
  ASSERT_FALSE(pushed.empty());
  EXPECT_EQ(pushed.front(), "I take \"rigth\" to mean \"right\": okay");
}

TEST_F(Language, ANounPhraseResolvesToTheObjectItDescribesOrTheRobotSaysItCannotFindIt) {
  // A definite phrase whose words the ball's schema confirms: resolved at once.
  EXPECT_EQ(reply("the red ball is heavy", 2.5), (std::vector<std::string>{"okay"}));
  EXPECT_EQ(count("\"ev\":\"schema.resolved\""), 1u);
  const auto ball =
      std::find_if(engine.belief().schemas().begin(), engine.belief().schemas().end(),
                   [](const auto& kv) { return kv.second.type == SchemaType::Object; });
  ASSERT_NE(ball, engine.belief().schemas().end());
  const HistoryEntry* weight = ball->second.history.latest(behaviors::kWeight);
  ASSERT_NE(weight, nullptr);
  EXPECT_EQ(std::get<std::string>(weight->attribute()->value), "heavy");
  // Nothing on the table is blue: after looking for 5 s the robot says so and the request fails.
  const std::vector<std::string> said = reply("touch the blue ball", 12.0);
  EXPECT_NE(std::find(said.begin(), said.end(), "I can't find the blue ball"), said.end())
      << (said.empty() ? "(nothing said)" : said.back());
  ASSERT_FALSE(trisk->ids().social->results().empty());
  const auto& last = trisk->ids().social->results().back();
  EXPECT_FALSE(last.achieved);
  EXPECT_EQ(last.why.kind, Failure::Kind::Reply) << words(last.why);
  EXPECT_EQ(words(last.why), "I can't find the blue ball");
  EXPECT_EQ(std::count_if(said.begin(), said.end(),
                          [](const std::string& s) { return s.starts_with("I can't do that"); }),
            0)
      << "the reference has said why already";
}

// "Never mind, pick it up": what runs is withdrawn and the act that follows is made, its "it"
// bound to what was said before it — or, with nothing said before, asked about.
TEST_F(Language, NeverMindThenAnActOnItBindsItToWhatWasSaidBefore) {
  EXPECT_EQ(reply("never mind, pick it up", 2.5),
            (std::vector<std::string>{"I don't know what you mean by it"}));
  EXPECT_EQ(count("\"motivation\":\"social\",\"score\""), 0u);
  EXPECT_EQ(reply("touch the red ball", 1.0), (std::vector<std::string>{"okay"}));
  EXPECT_EQ(count("told to stop"), 0u);
  EXPECT_EQ(reply("never mind, pick it up", 2.5), (std::vector<std::string>{"okay"}));
  EXPECT_GT(count("told to stop"), 0u) << "the touch, still running, withdrawn";
  EXPECT_EQ(count("\"motivation\":\"social\",\"score\""), 2u);
}

// "Move the red ball to the left." … "No, to the right." (thesis §5.2.2): the running request
// is withdrawn — its place, a location schema labelled "left", goes with it — and made again
// with a place labelled "right"; the withdrawn request's end is not reported as a failure.
TEST_F(Language, ACorrectedPlaceRevisesTheRunningRequest) {
  EXPECT_EQ(reply("move the red ball to the left", 2.5), (std::vector<std::string>{"okay"}));
  EXPECT_EQ(count("\"type\":\"location\",\"label\":\"left\""), 1u);
  const std::vector<std::string> said = reply("no, to the right", 2.5);
  EXPECT_EQ(said, (std::vector<std::string>{"okay"}));
  EXPECT_EQ(count("\"type\":\"location\",\"label\":\"right\""), 1u);
  EXPECT_EQ(count("\"achieved\":false,\"reason\":\"corrected\""), 1u);
  EXPECT_EQ(count("\"motivation\":\"social\",\"score\""), 2u);
  // The place of the first request is gone; the second's is 15 cm to the ball's right.
  std::size_t places = 0;
  for (const auto& [id, s] : engine.belief().schemas()) {
    if (s.type != SchemaType::Location) continue;
    ++places;
    EXPECT_EQ(s.label, "right");
  }
  EXPECT_EQ(places, 1u);
  // Without a running request there is nothing to correct; a place needs a verb that takes one.
  EXPECT_EQ(reply("touch the red ball to the left", 1.0),
            (std::vector<std::string>{"I can't touch something somewhere"}));
  EXPECT_EQ(reply("move the red ball", 2.5), (std::vector<std::string>{"where should I move it?"}));
}

// The names the lexicon gives are checked when the instance starts: a verb naming a fragment
// that is not defined fails then, naming the file, the line and the name (not mid-scenario,
// when somebody first says the word).
// The Trisk instance started over a copy of the language data with one lexicon line changed;
// what the start refused, prefixed by the file and line it named.
struct LexiconCheck : TriskWorld {
  std::string refusal(const std::string& from, const std::string& to) {
    namespace fs = std::filesystem;
    const fs::path data = fs::path(::testing::TempDir()) / "lexicon-check";
    fs::remove_all(data);
    fs::create_directories(data);
    fs::copy(kSource + "/behaviors/vision", data / "vision", fs::copy_options::recursive);
    fs::copy(kSource + "/behaviors/language", data / "language", fs::copy_options::recursive);
    std::stringstream lexicon;
    lexicon << std::ifstream(data / "language/lexicon.txt").rdbuf();
    std::string text = lexicon.str();
    const std::size_t at = text.find("\n" + from + "\n");
    if (at == std::string::npos) return "no line '" + from + "' in the lexicon";
    const auto line =
        2 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n');
    text.replace(at + 1, from.size(), to);
    std::ofstream(data / "language/lexicon.txt") << text;
    engine.attach(&body);
    planning = std::make_unique<Planning>(engine);
    try {
      trisk = start_trisk(engine, body.robot(), data.string(), planning.get(), {"social"});
      return "accepted";
    } catch (const LanguageError& e) {
      const std::string where =
          (data / "language/lexicon.txt").string() + ":" + std::to_string(line) + ": ";
      const std::string what = e.what();
      return what.starts_with(where) ? what.substr(where.size()) : "elsewhere: " + what;
    }
  }
};

TEST_F(LexiconCheck, AVerbNamingAnUnknownFragmentFailsAtStartNamingTheLine) {
  EXPECT_EQ(refusal("touch : Verb fragment=Tap objects=1 heard=yes",
                    "touch : Verb fragment=Tapp objects=1 heard=yes"),
            "fragment=Tapp is neither a plan fragment nor a condition");
}

// A description word's feature names the history field it matches (history_fields.hpp): a
// misspelt one, which would match nothing, fails at start.
TEST_F(LexiconCheck, AMisspeltHistoryFieldFailsAtStartNamingTheLine) {
  EXPECT_EQ(refusal("red : Color color=red heard=yes", "red : Color colr=red heard=yes"),
            "colr=red: no history field 'colr' a description matches "
            "(behaviors/history_fields.hpp), and no feature the grammar reads");
}

// A question's `field=` ("what colour is it") names the history field it reads.
TEST_F(LexiconCheck, AQuestionAskingAfterNoHistoryFieldFailsAtStartNamingTheLine) {
  EXPECT_EQ(refusal("color : Attribute field=color heard=yes",
                    "color : Attribute field=colour heard=yes"),
            "field=colour: no history field 'colour' (behaviors/history_fields.hpp)");
}

// ... and one whose values are not a category: what the robot would answer with is not words.
TEST_F(LexiconCheck, AQuestionAskingAfterAFieldOfAnotherTypeFailsAtStartNamingTheField) {
  EXPECT_EQ(refusal("color : Attribute field=color heard=yes",
                    "color : Attribute field=visual_location heard=yes"),
            "field=visual_location: the history field 'visual_location' holds a vector; what a "
            "question asks for is a category, a text");
}

}  // namespace
}  // namespace osm::behaviors
