// thesis §3.4.4 "Predicting Success Rates": outcome statistics of plan-fragment classes, kept
// incrementally per lookup tuple (class, slot, attribute field, attribute value) — plus the
// per-schema tuple (class, slot, "id", schema) and the baseline (class, null, null, null) — and
// the prediction made from them:
//
//   p_s  the minimum success likelihood over the lookup tuples, each backed off towards the
//        baseline while it has been seen fewer than `backoff_count` times
//   t_s  the largest mean success time among tuples with at least `time_min_count` successes
//        and a coefficient of variation at most `time_max_cv` (the thesis's pessimistic max)
//   t_r = t_s / p_s,   k = 1 / (1 + t_r / tau)
//
// A prediction costs O(lookups): one hash lookup per tuple, whatever the history length.
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>

namespace osm {

struct PredictionConfig {
  std::uint32_t backoff_count = 2;     // tuples seen fewer times lean on the baseline
  double prior_likelihood = 0.5;       // what the baseline leans on before it has data
  std::uint32_t time_min_count = 5;    // successes needed before a tuple's time is trusted
  double time_max_cv = 0.25;           // ... and the most relative spread it may have
  double default_outcome_time_s = 10;  // t_s when no tuple's time is trusted
  double patience_s = 300;             // tau
};

// One lookup tuple. The baseline has empty slot, field and value.
struct OutcomeKey {
  std::string_view cls;
  std::string_view slot;
  std::string_view field;
  std::string_view value;
};

// Counts and a Welford mean/variance of the times successes took.
struct OutcomeStats {
  std::uint64_t count = 0;
  std::uint64_t successes = 0;
  double mean_time_s = 0;
  double m2 = 0;

  void add(bool success, double elapsed_s);
  double likelihood() const { return count ? static_cast<double>(successes) / count : 0; }
  double time_variance() const { return successes > 1 ? m2 / (successes - 1) : 0; }
};

struct Prediction {
  double likelihood = 0;      // p_s
  double outcome_time_s = 0;  // t_s
  double success_rate_s = 0;  // t_r (infinite when p_s is 0)
  double k = 0;               // the factor a priority score is multiplied by
};

class OutcomeStatistics {
 public:
  explicit OutcomeStatistics(PredictionConfig config = {}) : config_(config) {}

  void add(const OutcomeKey& key, bool success, double elapsed_s);
  const OutcomeStats* find(const OutcomeKey& key) const;
  // `lookups` are the attribute and id tuples of a suggestion; `cls` names its class, whose
  // baseline joins them.
  Prediction predict(std::string_view cls, std::span<const OutcomeKey> lookups) const;

  const PredictionConfig& config() const { return config_; }
  std::size_t keys() const { return stats_.size(); }

 private:
  struct Hash {
    using is_transparent = void;
    std::size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
  };
  const OutcomeStats* find_joined(const OutcomeKey& key) const;

  PredictionConfig config_;
  std::unordered_map<std::string, OutcomeStats, Hash, std::equal_to<>> stats_;  // lookups only
  mutable std::string scratch_;  // the joined key being looked up: no allocation once warm
};

}  // namespace osm
