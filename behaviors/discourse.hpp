// thesis §3.5 (the language perspective), §3.3.1 (interaction histories): the discourse as the
// belief context keeps it — what a pronoun, "again" or "the other one" can stand for, and the
// words the person uses for things, all read from histories:
//
//  - the referents: the objects the noun phrases of the last utterance came to refer to
//    (Language writes them to its history as `referents` once its references resolve, or when a
//    question names them);
//  - the held object: the one whose `held` flag the grasp detector set;
//  - the touched ones: the objects a Tap succeeded on (their outcome histories);
//  - the person's words: from Hearing's `heard`, newest first, the words they said for each
//    shape and size ("circle" for what the shape recognizer calls a cylinder; "tokens" names
//    squares and circles), so that the robot describes things as the person does; after them
//    the robot's own (the lexicon's `default=yes` words: the Token Test's squares and circles).
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "engine/belief/belief_context.hpp"
#include "engine/language/lexicon.hpp"

namespace osm::behaviors {

// The objects the last utterance referred to, in the order said, those still believed in.
std::vector<SchemaId> last_referents(const BeliefContext& belief, ProcessId language);
// The object in the hand, if one is.
SchemaId held_object(const BeliefContext& belief);
// Every object the hand has held (its `held` set at some time), in the order first held.
std::vector<SchemaId> ever_held(const BeliefContext& belief);
// Every object a Tap succeeded on, in the order touched (`fragment`: the Tap class's id).
std::vector<SchemaId> acted_on(const BeliefContext& belief, ClassId fragment);

// The words the person used for attribute values, newest first: (field, value pattern, word),
// e.g. (shape, "cylinder|ball", "circle").
struct Vocabulary {
  struct Word {
    std::string field, value, word;
  };
  std::vector<Word> words;
  // The person's word for `value` of `field`, or empty.
  std::string word_for(const std::string& field, const std::string& value) const;
};
Vocabulary vocabulary(const BeliefContext& belief, ProcessId hearing, const Lexicon& lexicon);

// §3.5.2 speech output: an object's description from its categories, in the person's words
// ("the red circle"; with its size where another object of its colour and shape is seen).
std::string describe(const BeliefContext& belief, const Schema& object,
                     const Vocabulary& words = {});
// "a", "a and b", "a, b and c".
std::string join(const std::vector<std::string>& parts, const char* last = " and ");

}  // namespace osm::behaviors
