// thesis §3.5.2 (directive speech acts): the politeness people put around a request — "when you
// get a chance, touch the white square", "thanks in advance, could you …", "I'd be grateful if
// you'd place …", "…, that'd be lovely" — in words the lexicon may lack. It never blocks the
// request, and the request is never taken from a guess without saying so (language.cpp says
// what it was taken to be, and which words it did not know).
#pragma once
#include <optional>
#include <string_view>

#include "engine/language/parser.hpp"

namespace osm::behaviors {

// The request inside `utterance` (which does not parse whole: a word the lexicon lacks, or words
// the grammar does not fit) when every such word lies in what comes before it or after it, and
// that names nothing, places nothing and denies nothing (no colour, shape, pronoun, place, amount
// or "not"); what comes after it follows a pause (a comma, a full stop) and does not open a
// clause of its own ("…, then blorp it" is a request of its own); what comes before it does not
// end, with no pause, in a word the lexicon lacks ("pls touch …" is refused, naming "pls"). The
// request is the longest such stretch that parses as an act, a question or a negation; none if
// there is none.
std::optional<ParseResult> request_within(const Parser& parser, std::string_view utterance);

}  // namespace osm::behaviors
