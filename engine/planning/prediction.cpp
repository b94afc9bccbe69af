// thesis §3.4.4 — see prediction.hpp.
#include "engine/planning/prediction.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace osm {
namespace {

void join(std::string& out, const OutcomeKey& key) {
  out.clear();
  for (std::string_view part : {key.cls, key.slot, key.field, key.value}) {
    out += part;
    out.push_back('\x1f');
  }
}

}  // namespace

void OutcomeStats::add(bool success, double elapsed_s) {
  ++count;
  if (!success) return;
  ++successes;
  const double delta = elapsed_s - mean_time_s;
  mean_time_s += delta / static_cast<double>(successes);
  m2 += delta * (elapsed_s - mean_time_s);
}

void OutcomeStatistics::add(const OutcomeKey& key, bool success, double elapsed_s) {
  join(scratch_, key);
  auto it = stats_.find(std::string_view(scratch_));
  if (it == stats_.end()) it = stats_.emplace(scratch_, OutcomeStats{}).first;
  it->second.add(success, elapsed_s);
}

const OutcomeStats* OutcomeStatistics::find_joined(const OutcomeKey& key) const {
  join(scratch_, key);
  auto it = stats_.find(std::string_view(scratch_));
  return it == stats_.end() ? nullptr : &it->second;
}

const OutcomeStats* OutcomeStatistics::find(const OutcomeKey& key) const {
  return find_joined(key);
}

Prediction OutcomeStatistics::predict(std::string_view cls,
                                      std::span<const OutcomeKey> lookups) const {
  const auto n_backoff = static_cast<double>(config_.backoff_count);
  auto backed_off = [&](const OutcomeStats& s, double prior) {
    if (s.count >= config_.backoff_count) return s.likelihood();
    return (static_cast<double>(s.successes) + (n_backoff - s.count) * prior) / n_backoff;
  };
  double outcome_time = -1;
  auto consider_time = [&](const OutcomeStats& s) {
    if (s.successes < config_.time_min_count || s.mean_time_s <= 0) return;
    if (std::sqrt(s.time_variance()) / s.mean_time_s > config_.time_max_cv) return;
    outcome_time = std::max(outcome_time, s.mean_time_s);
  };

  const OutcomeStats* base = find_joined({cls, {}, {}, {}});
  const double base_likelihood =
      base ? backed_off(*base, config_.prior_likelihood) : config_.prior_likelihood;
  double likelihood = base_likelihood;
  if (base) consider_time(*base);
  for (const OutcomeKey& key : lookups) {
    const OutcomeStats* s = find_joined(key);
    if (s == nullptr) continue;  // never seen: no information
    likelihood = std::min(likelihood, backed_off(*s, base_likelihood));
    consider_time(*s);
  }

  Prediction p;
  p.likelihood = likelihood;
  p.outcome_time_s = outcome_time > 0 ? outcome_time : config_.default_outcome_time_s;
  p.success_rate_s =
      likelihood > 0 ? p.outcome_time_s / likelihood : std::numeric_limits<double>::infinity();
  p.k = 1.0 / (1.0 + p.success_rate_s / config_.patience_s);
  return p;
}

}  // namespace osm
