// The language perspective's parser (engine/language: grammar, lexicon, parser): Trisk's grammar
// and lexicon parse the thesis's utterances into verb, noun-phrase and description tokens; the
// choice among parses is deterministic; unknown words, ungrammatical and overlong utterances
// get a result that says what went wrong; bad grammar and lexicon files are refused naming the
// file and the line.
#include <gtest/gtest.h>

#include "engine/language/parser.hpp"
#include "tests/trisk_language.hpp"

namespace osm {
namespace {

const Parser& trisk() { return test::trisk_parser(); }

// The first node of `category` in the tree (below the utterance's politeness and core).
const ParseNode* first(const ParseNode& tree, std::string_view category) {
  const std::vector<const ParseNode*> found = tree.all(category);
  return found.empty() ? nullptr : found.front();
}

std::vector<std::string> texts(const std::vector<const ParseNode*>& nodes) {
  std::vector<std::string> out;
  for (const ParseNode* n : nodes) out.push_back(n->text);
  return out;
}

TEST(Parser, DirectiveHasAVerbTokenAndItsNounPhrases) {
  const ParseResult r = trisk().parse("Group the green block and the gray block.");
  ASSERT_TRUE(r.ok()) << r.message;
  const ParseNode* d = first(*r.tree, "Directive");
  ASSERT_NE(d, nullptr);
  const ParseNode* verb = d->child("Verb");
  ASSERT_NE(verb, nullptr);
  EXPECT_EQ(verb->entry->feature("fragment"), "Group");
  EXPECT_EQ(texts(d->all("NP")), (std::vector<std::string>{"the green block", "the gray block"}));
  // The description tokens of the first noun phrase: its colour and its shape.
  const ParseNode* np = d->all("NP").front();
  ASSERT_EQ(np->all("Color").size(), 1u);
  EXPECT_EQ(np->all("Color").front()->entry->feature("color"), "green");
  EXPECT_EQ(np->all("Shape").front()->entry->feature("shape"), "block");
  EXPECT_EQ(np->child("Det")->entry->feature("definite"), "yes");
}

TEST(Parser, MultiWordVerbsAndSynonymsAreOneToken) {
  const ParseResult r = trisk().parse("please pick up the grey cube");
  ASSERT_TRUE(r.ok()) << r.message;
  const ParseNode* verb = first(*r.tree, "Verb");  // ("please" a politeness before it)
  ASSERT_NE(verb, nullptr);
  EXPECT_EQ(verb->text, "pick up");
  EXPECT_EQ(verb->entry->feature("fragment"), "PickUp");
  const ParseNode* np = first(*r.tree, "NP");
  EXPECT_EQ(np->all("Color").front()->entry->feature("color"), "gray");
  EXPECT_EQ(np->all("Shape").front()->entry->feature("shape"), "block");
}

TEST(Parser, DescriptionLinksANounPhraseToAProperty) {
  const ParseResult r = trisk().parse("The red apple is heavy.");
  ASSERT_TRUE(r.ok()) << r.message;
  const ParseNode* d = first(*r.tree, "Description");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->child("NP")->text, "the red apple");
  const ParseNode* weight = d->child("Weight");
  ASSERT_NE(weight, nullptr);
  EXPECT_EQ(weight->entry->feature("set"), "SetHeavy");
}

TEST(Parser, BadUtterancesSayWhatWentWrong) {
  const ParseResult unknown = trisk().parse("touch the blorple block");
  EXPECT_EQ(unknown.status, ParseResult::Status::UnknownWord);
  EXPECT_EQ(unknown.word, "blorple");
  EXPECT_EQ(unknown.understood, "touch the block");
  EXPECT_EQ(unknown.message, "I know \"touch the block\" but not the word \"blorple\"");
  // Several unknown words, and nothing understood without them: each named.
  const ParseResult two = trisk().parse("glorp the blorple");
  EXPECT_EQ(two.unknown, (std::vector<std::string>{"glorp", "blorple"}));
  EXPECT_EQ(two.message, "I don't know the words \"glorp\" and \"blorple\"");

  const ParseResult odd = trisk().parse("the block the touch ball");
  EXPECT_EQ(odd.status, ParseResult::Status::Ungrammatical);
  EXPECT_EQ(odd.word, "touch");
  EXPECT_EQ(odd.message, "I didn't understand \"the block the touch ball\" from \"touch\" on");

  const ParseResult short_ = trisk().parse("touch the red");
  EXPECT_EQ(short_.status, ParseResult::Status::Ungrammatical);
  EXPECT_NE(short_.message.find("stops too soon"), std::string::npos) << short_.message;

  EXPECT_EQ(trisk().parse(" ... ").status, ParseResult::Status::Empty);

  std::string many = "touch the red ball";
  for (int i = 0; i < 15; ++i) many += " and the red ball";
  const ParseResult long_ = trisk().parse(many);
  EXPECT_EQ(long_.status, ParseResult::Status::TooLong);
  EXPECT_EQ(long_.message, "that is too long for me: 64 words, and I take at most 60");
  const Parser roomy(trisk().grammar(), trisk().lexicon(), ParserConfig{.max_words = 70});
  EXPECT_TRUE(roomy.parse(many).ok());
}

// A 500-word utterance is refused with a reply, quickly, whatever it says.
// A word of any script is a word: one the lexicon lacks is named in the reply, never dropped
// (the robot once touched the red square when told "touch the синий square"); typographic
// punctuation separates words, and ’ is an apostrophe; a byte that is not UTF-8 stays in its word.
TEST(Parser, AWordOutsideAsciiIsNamedNotDropped) {
  const ParseResult cyrillic = trisk().parse("Touch the синий square.");
  EXPECT_EQ(cyrillic.status, ParseResult::Status::UnknownWord);
  EXPECT_EQ(cyrillic.word, "синий");
  EXPECT_EQ(cyrillic.message, "I know \"touch the square\" but not the word \"синий\"");
  EXPECT_EQ(Lexicon::words("the red circle\u2019s \u2014 “ok”\u00a0now"),
            (std::vector<std::string>{"the", "red", "circle's", "ok", "now"}));
  EXPECT_EQ(Lexicon::words("touch the r\xff"
                           "ed block"),
            (std::vector<std::string>{"touch", "the",
                                      "r\xff"
                                      "ed",
                                      "block"}));
  EXPECT_EQ(trisk()
                .parse("touch the r\xff"
                       "ed block")
                .status,
            ParseResult::Status::UnknownWord);
}

TEST(Parser, FiveHundredWordsAreRefusedCleanly) {
  std::string many = "touch the red ball";
  for (int i = 0; i < 124; ++i) many += " and the red ball";
  const ParseResult r = trisk().parse(many);
  EXPECT_EQ(r.status, ParseResult::Status::TooLong);
  EXPECT_FALSE(r.tree);
  EXPECT_EQ(r.message, "that is too long for me: 500 words, and I take at most 60");
}

// An ambiguous grammar: "x y z" is both (x y) z and x (y z); the earlier top rule wins.
TEST(Parser, ChoiceAmongParsesFollowsRuleOrder) {
  const Lexicon lex = Lexicon::parse("x : X\ny : Y\nz : Z\n", "l.txt");
  const auto top = [&](const std::string& grammar) {
    const Parser p(Grammar::parse(grammar, "g.cfg"), lex);
    const ParseResult r = p.parse("x y z");
    EXPECT_TRUE(r.ok()) << r.message;
    return r.tree->children.front().category;
  };
  EXPECT_EQ(top("S -> Left | Right\nLeft -> XY Z\nRight -> X YZ\nXY -> X Y\nYZ -> Y Z\n"), "Left");
  EXPECT_EQ(top("S -> Right | Left\nLeft -> XY Z\nRight -> X YZ\nXY -> X Y\nYZ -> Y Z\n"), "Right");
  // A left-recursive rule parses too.
  const Parser list(Grammar::parse("S -> S X | X\n", "g.cfg"), lex);
  EXPECT_TRUE(list.parse("x x x x").ok());
}

std::string refusal(const std::string& grammar, const std::string& lexicon) {
  try {
    Parser(Grammar::parse(grammar, "bad.cfg"), Lexicon::parse(lexicon, "bad.txt"));
  } catch (const LanguageError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(Parser, BadGrammarOrLexiconNamesFileAndLine) {
  const std::string lex = "x : X\n";
  EXPECT_EQ(refusal("S -> X\nT X\n", lex), "bad.cfg:2: expected 'SYMBOL -> SYMBOLS | SYMBOLS ...'");
  EXPECT_EQ(refusal("# rules\nS -> X | | X\n", lex), "bad.cfg:2: an empty alternative for 'S'");
  EXPECT_EQ(refusal("S -> X\n\nS -> Y\n", lex),
            "bad.cfg:3: 'Y' heads no rule and is no category of bad.txt");
  EXPECT_EQ(refusal("# nothing\n", lex), "bad.cfg: no rules");
  EXPECT_EQ(refusal("S -> X\n", "x X\n"), "bad.txt:1: expected 'WORDS : CATEGORY [KEY=VALUE ...]'");
  EXPECT_EQ(refusal("S -> X\n", "x : X\nRed : X\n"), "bad.txt:2: 'Red' is not a lower-case word");
  EXPECT_EQ(refusal("S -> X\n", "x : X color\n"), "bad.txt:1: expected KEY=VALUE, not 'color'");
  EXPECT_EQ(refusal("S -> X\n", "x : X\n"), "(accepted)");
  try {
    Grammar::load("/nonexistent/grammar.cfg");
    ADD_FAILURE() << "a missing file was accepted";
  } catch (const LanguageError& e) {
    EXPECT_EQ(std::string(e.what()),
              "/nonexistent/grammar.cfg: cannot read the language file: No such file or "
              "directory");
  }
}

}  // namespace
}  // namespace osm
