// thesis §3.5.1: what a noun phrase (behaviors/meaning.hpp) refers to among the object schemas
// as the belief context stands — the objects its description tokens fit
// (engine/belief/reference.hpp), those in its place ("behind the red square": on that side of the
// landmark, the nearest such first), put in its order ("the leftmost": by where they are seen; "the
// smaller": by the widths vision measured), the first meant. A definite phrase needs one; two
// equally good ones make it ambiguous, unless it ranks them (two circles as far left as each other:
// the nearer the robot is taken, and `tied` says so, for the robot to say which it took). A plural
// is every one it fits, from the robot's left to its right ("two squares": the first two).
#pragma once
#include <span>
#include <string>
#include <vector>

#include "behaviors/meaning.hpp"
#include "engine/belief/belief_context.hpp"

namespace osm::behaviors {

struct Referents {
  std::vector<SchemaId> fit;      // every object it fits, in its order (a plural: left to right)
  SchemaId referent = kNoSchema;  // the one meant, if one is
  bool ambiguous = false;         // definite, and several fit equally: `fit` holds them
  bool tied = false;              // ranked, and the first two equally so: the first was taken
  bool no_landmark = false;       // its landmark ("behind the red square") is not found
};

// `phrase`'s referents among the object schemas, leaving out `excluded` ("the other one": what
// was just said). With `settle` false only objects whose categories confirm every token count
// (the robot may yet see more); with it true, an uncontradicted partial match will do.
Referents resolve(const BeliefContext& belief, const Phrase& phrase, bool settle,
                  std::span<const SchemaId> excluded = {});

// The first of `objects` in `phrase`'s order (its rank: "bigger"); none when they tie.
Referents resolve_among(const BeliefContext& belief, const Phrase& phrase,
                        std::vector<SchemaId> objects);

// Every object schema, from the robot's left to its right.
void left_to_right(const BeliefContext& belief, std::vector<SchemaId>& objects);

}  // namespace osm::behaviors
