// thesis §3.5.2 (speech output: "object descriptions ... from the category labels within the
// interaction history"), §1.1.4 and §3.4.4 (affordances as predicted outcomes): answering
// questions from the belief context as it stands, in the person's words (discourse.hpp).
//
//   what color is the ball · what's the colour of it · how big is it   the referent's category
//   what is the red thing                          what it is ("that is the red circle")
//   is the green block heavy · is it big · is the white circle a square
//                                                  "yes" / "no, it is light" / "I don't know"
//   is the red square to the left of the blue circle   "yes" / "no, it is behind it"
//   is there a black square · are there any green circles · do you see a triangle
//                                                  "yes, there are two" / "no, I see no …"
//   is the battery liftable · can you lift the white square?
//                                                  the predicted success of the fragment (Lift,
//                                                  Tap, …): above one half "yes", below "probably
//                                                  not"; the prior (no experience): whether the
//                                                  hand reaches it from above ("yes, I think so:
//                                                  I can reach it, though I haven't tried yet")
//   what did you touch · what have you picked up · did you touch the red circle
//                                                  what the verb's fragment succeeded on
//   what are you holding · are you holding the red circle
//   which tokens are red · which circle is the largest · which circles do you see
//   how many circles are there · count the squares
//   where is the green square                      its nearest neighbour and the side it is on
//   what do you see · what is on the table · describe the red circle
//
// The Token Test's questions (thesis §5.2) are "which", "how many" and "where". A noun phrase is
// resolved by the caller (`Refer`: pronouns from the discourse, the rest among what is seen now);
// one it cannot resolve is answered "I don't see …", one that fits several "I don't know which
// one you mean …".
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "behaviors/discourse.hpp"
#include "behaviors/referents.hpp"
#include "engine/language/parser.hpp"

namespace osm::behaviors {

class Trisk;

struct Answer {
  std::string text;
  std::vector<SchemaId> about;  // the objects it named: what a pronoun next refers to
};

using Refer = std::function<Referents(const Phrase&)>;

Answer answer(const Trisk& t, const BeliefContext& belief, const ParseNode& question,
              const Refer& refer, const Vocabulary& words);

// The objects the robot did the verb's `fragment` to ("touch": every Tap that succeeded; "pick
// up": every Lift, Explore or HandMe), in the order done.
std::vector<SchemaId> done_to(const Trisk& t, const BeliefContext& belief,
                              const std::string& fragment);

// Whether the robot can do `fragment` to `object` ("can you lift it?"), from the predicted
// success of the plan fragment that does it; with no experience of it, from the arm's reach.
std::string can_do(const Trisk& t, const std::string& fragment, SchemaId object);

// What to say when a definite noun phrase fits several objects equally: which attribute tells
// them apart ("there is a large one and a small one"), or which of the phrase's words the robot
// cannot tell of them ("I can't tell which one is small"), rather than picking one.
std::string which_one(const BeliefContext& belief, const Phrase& phrase,
                      const std::vector<SchemaId>& candidates, const Vocabulary& words = {});

}  // namespace osm::behaviors
