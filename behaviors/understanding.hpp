// thesis §3.5.2, §5.2.1–5.2.2: understanding a parse tree of Trisk's grammar
// (behaviors/language/grammar.cfg) — what it asks the robot to do, before anything is done: the
// requests to make one after another (each a plan fragment and the noun phrases it is bound to,
// behaviors/meaning.hpp), a correction of the running one, a question, or a reply. The Language
// process (language.cpp) resolves what the phrases point back to and acts on it.
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "behaviors/meaning.hpp"
#include "engine/base/ids.hpp"
#include "engine/language/parser.hpp"

namespace osm::behaviors {

// The two language acts a request may name instead of a plan fragment: the language turns them
// into fragments itself (a stack into a Move onto the one below for each object, an unstacking
// into a SetDown or a Move of each object off the pile).
inline constexpr char kStackAct[] = "Stack";
inline constexpr char kUnstackAct[] = "Unstack";

// One request to the social motivation: a fragment and the noun phrases it is bound to.
struct Request {
  std::string fragment;         // a plan fragment, or a language act (kStackAct, kUnstackAct)
  std::vector<Phrase> objects;  // what it acts on
  bool description = false;     // a SetX: requested at once, never queued
  // A place ("to the left of the green block"): its relation or direction, and the landmark's
  // noun phrase (none for a bare direction: the object itself is the landmark). A stack's
  // "with the red one on top": `top` (or `bottom`), and the landmark is that one.
  std::string place{};
  std::optional<Phrase> landmark{};
  SchemaId landmark_bound = kNoSchema;  // the landmark, when it is known ("stack": the one below)
  int landmark_from = -1;         // a landmark that points back: the clause whose object it is
  std::optional<Phrase> other{};  // "between the x and the y": the y (x is the landmark); a
                                  // stack's other end ("… and the yellow one on top")
  std::vector<Phrase> except{};   // "… except the yellow one": never these
  std::string manner{};           // "slow" or "quick": how fast the arm moves for it
  double distance = 0;            // a push's, in metres (0: the usual)
  double angle = 0;               // a turn's, in degrees counterclockwise seen from above
  std::string verb{};             // as said: "touch", "pick up"
  int clause = 0;                 // which of the utterance's requests it came from
  // The objects its phrases refer to, once known (kNoSchema: to be found by a reference), and for
  // each phrase that points back within the utterance ("… and put it on the blue square") the
  // clause whose objects it means (-1: none).
  std::vector<SchemaId> bound{};
  std::vector<int> antecedent{};
  // For each phrase whose landmark points back ("the square nearest to it"), the clause whose
  // object that is (-1: none, or the discourse's).
  std::vector<int> grounds{};
};

// What an understood utterance asks for.
struct Understood {
  // Requests to make one after another (§5.2.1: "touch the x and the y" is a sequential plan).
  std::vector<Request> sequence;
  // A correction of the last request (§5.2.2): "no, the red square" — the noun phrase that
  // replaces its last one; "no, to the right": the place or way (a Place or Way node).
  std::optional<Phrase> correction;
  const ParseNode* corrected_place = nullptr;
  std::string reply;  // when nothing can be done: why
  bool stop = false;  // "stop", "wait", "never mind": withdraw what is running, halt the arm
  // "if there is a black circle, …": the phrase that must fit an object for the sequence to be
  // done (else the robot says there is none, and does nothing).
  std::optional<Phrase> condition;
  // "pick up the blue circle or the red square": the phrases of which the request's is to be
  // one (the Language process chooses, and says which).
  std::vector<Phrase> choices;
  std::string note;      // what to say instead of "okay" ("together with …": which one first)
  bool negated = false;  // "don't touch the red circle": the sequence is what not to do
  // "again", "do that again": the last request once more; "do the same with the blue square",
  // "now the blue one", a phrase alone: the last request's verb with these objects (or, after
  // the robot asked which one was meant, the answer).
  bool repeat = false;
  std::vector<Phrase> objects_alone;
  const ParseNode* question = nullptr;  // a question: answered (questions.cpp), nothing done
  // "of the circles, touch the red one": what "one" is a kind of.
  std::optional<Phrase> context;
  // "can you lift the white square?" (no "please"): asked whether it can, not to do it.
  bool ability = false;
};

// Sets `r`'s place from a Place node ("to the left of the green block", "to the right").
void read_place(const ParseNode& place, Request& r);
// Sets `r`'s place or way from a correction's Place or Way node: "no, to the right" (a bare
// direction for a request beside a landmark changes only the side: "to the left of the green
// square, actually make that the right"), "…, right I mean".
void correct_place(const ParseNode& node, Request& r);

// What `utterance` (a parse tree's root, an Utterance) asks for.
Understood understand(const ParseNode& utterance);


}  // namespace osm::behaviors
