// thesis §3.5.1: how a reference process finds its referent — the description tokens of its
// noun phrase ("green", "block") matched against the categorical attributes in the object
// schemas' interaction histories (`color`, `shape`, `weight`, ...). A schema matches when no
// token contradicts it (its latest value of that field differs); it matches fully when every
// token is confirmed (a token's value may name alternatives, `a|b`). "The" needs a unique best
// match; "a" takes the first (lowest id). What a phrase's words mean is the grammar's to say
// (the Trisk instance reads its noun phrases in behaviors/meaning.hpp).
#pragma once
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "engine/belief/belief_context.hpp"

namespace osm {

struct DescriptionToken {
  std::string field, value;  // e.g. color = green; alternatives as shape = cylinder|ball
  bool operator==(const DescriptionToken&) const = default;
  // Whether an attribute value confirms the token: it is the value or one of its alternatives
  // (a "circle" is whatever round silhouette the shape recognizer names).
  bool admits(std::string_view v) const;
};

struct ReferentSearch {
  SchemaId referent = kNoSchema;
  bool ambiguous = false;            // more than one best match for a definite phrase
  std::vector<SchemaId> candidates;  // ... those best matches, in id order
};

// The referent among the object schemas. With `settle` false only full matches count (the
// robot may yet see more); with it true a unique uncontradicted partial match will do (the
// time to look is up).
ReferentSearch find_referent(const BeliefContext& belief, std::span<const DescriptionToken> tokens,
                             bool definite, bool settle);

// Every object schema that confirms all of `tokens` (a plural: "the circles"), in id order.
std::vector<SchemaId> find_every(const BeliefContext& belief,
                                 std::span<const DescriptionToken> tokens);

}  // namespace osm
