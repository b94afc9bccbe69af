// Matching a noun phrase's description tokens to object schemas — see reference.hpp.
#include "engine/belief/reference.hpp"

#include <algorithm>

namespace osm {

bool DescriptionToken::admits(std::string_view v) const {
  std::string_view rest = value;
  for (;;) {
    const std::size_t bar = rest.find('|');
    if (rest.substr(0, bar) == v) return true;
    if (bar == rest.npos) return false;
    rest.remove_prefix(bar + 1);
  }
}

ReferentSearch find_referent(const BeliefContext& belief, std::span<const DescriptionToken> tokens,
                             bool definite, bool settle) {
  // Each uncontradicted object schema with the number of tokens it confirms.
  std::vector<std::pair<SchemaId, std::size_t>> matches;
  for (const auto& [id, s] : belief.schemas()) {
    if (s.type != SchemaType::Object) continue;
    std::size_t confirmed = 0;
    bool contradicted = false;
    for (const DescriptionToken& t : tokens) {
      const HistoryEntry* e = s.history.latest(t.field);
      const std::string* v =
          e && e->attribute() ? std::get_if<std::string>(&e->attribute()->value) : nullptr;
      if (v == nullptr) continue;
      if (t.admits(*v)) {
        ++confirmed;
      } else {
        contradicted = true;
      }
    }
    if (!contradicted) matches.emplace_back(id, confirmed);
  }
  std::size_t best = 0;
  for (const auto& m : matches) best = std::max(best, m.second);
  if (!settle && best < tokens.size()) return {};
  if (settle && best == 0 && !tokens.empty()) return {};
  ReferentSearch out;
  for (const auto& [id, confirmed] : matches) {
    if (confirmed == best) out.candidates.push_back(id);
  }
  if (out.candidates.empty()) return out;
  if (definite && out.candidates.size() > 1) {
    out.ambiguous = true;
    return out;
  }
  out.referent = out.candidates.front();
  out.candidates.clear();
  return out;
}

std::vector<SchemaId> find_every(const BeliefContext& belief,
                                 std::span<const DescriptionToken> tokens) {
  const ReferentSearch full = find_referent(belief, tokens, true, false);
  if (full.referent != kNoSchema) return {full.referent};
  return full.candidates;
}

}  // namespace osm
