// Judging a scenario run — see judge.hpp.
#include "sim/judge.hpp"

#include <re2/re2.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

namespace osm::sim {
namespace {

constexpr double kLiftedAbove = 0.03;    // m above where it came to rest
constexpr double kTracksWithin = 0.05;   // m: a schema tracks the object nearest it within this
constexpr double kOnTableWithin = 0.01;  // m: a bottom this near the table top's height is on it
constexpr double kStillWithin = 0.01;    // m: an object this near where it started is still
constexpr double kAcrossAllowed = 0.02;  // m: a displacement may stray this far across, at least
constexpr double kOffTable = -0.05;      // m: below the table top's underside: off the table
constexpr double kTouchGap = 1.5;        // s without contact before a touch of it is a new one

// Whether `v` is within the expectation's min..max (either may be absent).
bool in_range(const Expectation& x, double v) {
  return (!x.max || v <= *x.max) && (!x.min || v >= *x.min);
}

// "touched [a, b]".
std::string touched_list(const std::vector<std::string>& touched) {
  std::string out = "touched [";
  for (std::size_t i = 0; i < touched.size(); ++i) out += (i ? ", " : "") + touched[i];
  return out + "]";
}

// A `touched` expectation against the first touches of each object (`firsts`) or, for an
// object named twice ("touch it again": [A, A]), every touch (`every`).
bool touched_as_expected(const Expectation& x, const std::vector<std::string>& firsts,
                         const std::vector<std::string>& every, std::string& observed) {
  std::vector<std::string> named = x.objects;
  std::sort(named.begin(), named.end());
  const bool again = std::adjacent_find(named.begin(), named.end()) != named.end();
  const std::vector<std::string>& seen = again ? every : firsts;
  observed = touched_list(seen);
  std::vector<std::string> of_these;
  for (const std::string& id : seen) {
    if (std::find(x.objects.begin(), x.objects.end(), id) != x.objects.end())
      of_these.push_back(id);
    else if (x.only)
      return false;
  }
  if (of_these.size() != x.objects.size()) return false;
  return !x.in_order || of_these == x.objects;
}

// Whether an object offset by `d` from another (x away from the robot, y to its left) is in
// `relation` to it; `on`: resting on its top (a token carried over another is not on it).
bool in_relation(const std::string& relation, const Eigen::Vector3d& d) {
  if (relation == "left_of") return d.y() > 0.03 && std::abs(d.y()) > std::abs(d.x());
  if (relation == "right_of") return d.y() < -0.03 && std::abs(d.y()) > std::abs(d.x());
  if (relation == "behind") return d.x() > 0.03 && std::abs(d.x()) > std::abs(d.y());
  if (relation == "in_front_of") return d.x() < -0.03 && std::abs(d.x()) > std::abs(d.y());
  if (relation == "beside") return d.head<2>().norm() < 0.2 && std::abs(d.z()) < 0.03;
  return d.z() > 0.02 && d.z() < 0.07 && d.head<2>().norm() < 0.05;
}

// How many of the utterances a pattern has been matched against, and how many matched: each
// utterance is matched once, when it is new, however often the expectation is asked.
struct SaidCount {
  std::size_t scanned = 0;
  long matched = 0;
};

// A `said` expectation: the robot said something matching its pattern (within min..max times).
bool said_as_expected(const Expectation& x, const std::vector<std::string>& said, SaidCount& count,
                      std::string& observed) {
  observed = said.empty() ? "said nothing" : "last said \"" + said.back() + "\"";
  for (; count.scanned < said.size(); ++count.scanned) {
    count.matched += RE2::PartialMatch(said[count.scanned], *x.said);
  }
  const long times = count.matched;
  if (!x.min && !x.max) return times > 0;
  observed += ", " + std::to_string(times) + " times in all";
  return in_range(x, static_cast<double>(times));
}

// A `belief` expectation: the object schema nearest the object at `at` (within the expectation's
// max) has the categorical value asked.
bool believed(const Expectation& x, const Engine& engine, const std::optional<Eigen::Vector3d>& at,
              std::string& observed) {
  const Schema* best = nullptr;
  double nearest = x.max.value_or(kTracksWithin);
  for (const auto& [id, s] : engine.belief().schemas()) {
    if (s.type != SchemaType::Object) continue;
    const HistoryEntry* loc = s.history.latest("location");
    const Vector* v = loc ? std::get_if<Vector>(&loc->attribute()->value) : nullptr;
    if (!at || !v || v->size() < 2) continue;
    const double d = std::hypot((*v)[0] - at->x(), (*v)[1] - at->y());
    if (d <= nearest) nearest = d, best = &s;
  }
  if (best == nullptr) return observed = "no object schema tracks it", false;
  const HistoryEntry* e = best->history.latest(x.field);
  const std::string* value = e ? std::get_if<std::string>(&e->attribute()->value) : nullptr;
  observed = "schema " + std::to_string(best->id) + " has " + x.field + " = " +
             (value ? *value : std::string("nothing"));
  return value && *value == x.value;
}

}  // namespace

std::string fixed(double v, int digits) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// What the run has seen so far, for triggers and expectations.
struct Judge::Watch {
  const GroundTruth& truth;
  const Engine& engine;
  std::map<std::string, Eigen::Vector3d> start;  // where each object first came to rest
  std::map<std::string, double> start_yaw;       // ... and how it was turned
  std::map<std::string, double> highest;         // highest z above its rest
  std::map<std::string, double> farthest;        // farthest from where it started
  std::vector<std::string> touched;              // first touches, in order
  std::vector<double> touched_at;                // ... and when (simulated seconds)
  double acted_s = 0;                            // when an action last held the arm or the hand
  // Every touch, a new one when the hand comes back to an object after `kTouchGap` without
  // touching it ("touch it again": two), in order; and when each object was last in contact.
  std::vector<std::string> touches{};
  std::map<std::string, double> last_contact{};
  std::vector<Fall> fell{};  // what fell off the table, in order
  // Each `said` expectation's count so far (a cache: asking does not change what is judged).
  mutable std::map<const Expectation*, SaidCount> said_counts{};

  std::optional<Eigen::Vector3d> where(const std::string& id) const {
    const GroundTruth::Object* o = truth.object(id);
    if (o == nullptr) return std::nullopt;
    return o->at;
  }
  bool lifted(const std::string& id) const {
    auto it = highest.find(id);
    return it != highest.end() && it->second > kLiftedAbove;
  }
  void observe(double now_s) {
    for (const GroundTruth::Object& o : truth.objects) {
      if (!start.contains(o.id)) start[o.id] = o.at, start_yaw[o.id] = o.yaw;
      highest[o.id] = std::max(highest[o.id], o.at.z() - start[o.id].z());
      farthest[o.id] = std::max(farthest[o.id], (o.at - start[o.id]).norm());
      if (o.bottom < kOffTable &&
          std::none_of(fell.begin(), fell.end(), [&](const Fall& f) { return f.id == o.id; })) {
        fell.push_back({o.id, now_s});
      }
    }
    // (The neck's looking is an action too, and always on: only the arm's and the hand's count.)
    if (engine.holder("arm") != kNoProcess || engine.holder("hand") != kNoProcess) {
      acted_s = now_s;
    }
    for (const std::string& id : truth.hand_contacts) {
      if (std::find(touched.begin(), touched.end(), id) == touched.end()) {
        touched.push_back(id);
        touched_at.push_back(now_s);
      }
      const auto last = last_contact.find(id);
      if (last == last_contact.end() || now_s - last->second > kTouchGap) touches.push_back(id);
      last_contact[id] = now_s;
    }
  }
};

bool Judge::holds(const Expectation& x, const Watch& w, std::string& observed) {
  using K = Expectation::Kind;
  switch (x.kind) {
    case K::Touched: return touched_as_expected(x, w.touched, w.touches, observed);
    case K::Lifted: {
      if (x.objects.size() == 1) {
        const auto it = w.highest.find(x.objects[0]);
        observed = "highest " + fixed(it == w.highest.end() ? 0 : it->second) + " m above rest";
        return w.lifted(x.objects[0]);
      }
      std::size_t n = 0;
      observed = "lifted [";
      for (const std::string& id : x.objects) {
        if (w.lifted(id)) observed += (n++ ? ", " : "") + id;
      }
      observed += "]";
      return n == x.exactly.value_or(x.objects.size());
    }
    case K::Held: {
      const auto at = w.where(x.objects[0]);
      const auto& hc = w.truth.hand_contacts;
      const bool in_hand = std::find(hc.begin(), hc.end(), x.objects[0]) != hc.end();
      const double up = at ? at->z() - w.start.at(x.objects[0]).z() : 0;
      observed =
          std::string(in_hand ? "in the hand" : "not in the hand") + ", " + fixed(up) + " m up";
      return in_hand && up > kLiftedAbove;
    }
    case K::Distance: {
      const auto a = w.where(x.objects[0]), b = w.where(x.objects[1]);
      if (!a || !b) return observed = "an object is gone", false;
      const double d = (*a - *b).head<2>().norm();
      observed = "distance " + fixed(d) + " m";
      return in_range(x, d);
    }
    case K::Relation: {
      const auto a = w.where(x.objects[0]), b = w.where(x.objects[1]);
      if (!a || !b) return observed = "an object is gone", false;
      const Eigen::Vector3d d = *a - *b;
      observed = "offset (" + fixed(d.x()) + ", " + fixed(d.y()) + ", " + fixed(d.z()) + ") m";
      return in_relation(x.relation, d);
    }
    case K::Moved: {
      const auto a = w.where(x.objects[0]);
      if (!a) return observed = "the object is gone", false;
      const double d = (*a - w.start.at(x.objects[0])).head<2>().norm();
      observed = "moved " + fixed(d) + " m";
      return in_range(x, d);
    }
    case K::Said: return said_as_expected(x, w.truth.spoken, w.said_counts[&x], observed);
    case K::Belief: return believed(x, w.engine, w.where(x.objects[0]), observed);
    case K::Displaced: {
      const auto a = w.where(x.objects[0]);
      if (!a) return observed = "the object is gone", false;
      const Eigen::Vector2d d = (*a - w.start.at(x.objects[0])).head<2>();
      const Eigen::Vector2d dir = *direction_vector(x.direction);
      const double along = d.dot(dir), across = std::abs(d.x() * dir.y() - d.y() * dir.x());
      observed =
          "displaced " + fixed(along) + " m " + x.direction + ", " + fixed(across) + " m across";
      return in_range(x, along) && across < std::max(along / 2, kAcrossAllowed);
    }
    case K::Turned: {
      const GroundTruth::Object* o = w.truth.object(x.objects[0]);
      if (o == nullptr) return observed = "the object is gone", false;
      // Signed, counterclockwise seen from above, in (-180, 180].
      double turn = std::remainder(o->yaw - w.start_yaw.at(x.objects[0]), 2 * M_PI) * 180 / M_PI;
      if (turn <= -180) turn += 360;
      observed = "turned " + fixed(turn, 1) + " degrees";
      return in_range(x, turn);
    }
    case K::OnTable: {
      const GroundTruth::Object* o = w.truth.object(x.objects[0]);
      if (o == nullptr) return observed = "the object is gone", false;
      const bool over = over_table_top(o->at.head<2>());
      observed = "its bottom " + fixed(o->bottom) + " m above the table top" +
                 (over ? "" : ", not over the table");
      return over && std::abs(o->bottom) <= kOnTableWithin;
    }
    case K::Still: {
      double most = 0;
      std::string which;
      for (const auto& [id, d] : w.farthest) {
        if (d > most) most = d, which = id;
      }
      observed = touched_list(w.touched) + ", " +
                 (which.empty() ? "nothing moved" : which + " moved " + fixed(most) + " m");
      return w.touched.empty() && most <= kStillWithin;
    }
    case K::Schemas: {
      const auto n =
          std::count_if(w.engine.belief().schemas().begin(), w.engine.belief().schemas().end(),
                        [](const auto& kv) { return kv.second.type == SchemaType::Object; });
      observed = std::to_string(n) + " object schemas";
      return in_range(x, static_cast<double>(n));
    }
  }
  return false;
}

Judge::Judge(const Scenario& scenario, const GroundTruth& truth, const Engine& engine)
    : scenario_(scenario),
      watch_(std::make_unique<Watch>(Watch{truth, engine, {}, {}, {}, {}, {}, {}, 0})),
      seen_(scenario.expectations.size(), false),
      observed_(scenario.expectations.size()) {}

Judge::~Judge() = default;

void Judge::observe(double now_s) { watch_->observe(now_s); }

bool Judge::triggered(const Trigger& t, double now_s,
                      std::optional<double> previous_fired_s) const {
  const Watch& w = *watch_;
  switch (t.kind) {
    case Trigger::Kind::At: return now_s >= t.at_s;
    case Trigger::Kind::Idle:
      return previous_fired_s && now_s - *previous_fired_s >= t.at_s && now_s - w.acted_s >= t.at_s;
    case Trigger::Kind::HandNear: {
      const auto at = w.where(t.object);
      return at && (w.truth.tool - *at).norm() <= t.within_m;
    }
    case Trigger::Kind::Lifted: return w.lifted(t.object);
    case Trigger::Kind::Active: return w.engine.has_active(t.cls);
  }
  return false;
}

void Judge::check(double now_s) {
  for (std::size_t i = 0; i < scenario_.expectations.size(); ++i) {
    const Expectation& x = scenario_.expectations[i];
    const bool in_window = x.never || (x.within_s && now_s <= *x.within_s + 1e-9);
    if (!in_window || seen_[i]) continue;
    std::string what;
    if (holds(x, *watch_, what)) {
      seen_[i] = true;
      observed_[i] = what + " at " + fixed(now_s, 2) + " s";
    }
  }
}

std::vector<ExpectationResult> Judge::results() const {
  std::vector<ExpectationResult> out;
  for (std::size_t i = 0; i < scenario_.expectations.size(); ++i) {
    const Expectation& x = scenario_.expectations[i];
    ExpectationResult r{&x, false, {}};
    std::string now_what;
    if (x.never) {
      r.met = !seen_[i];
      r.observed = seen_[i] ? observed_[i] : "never: " + (holds(x, *watch_, now_what), now_what);
    } else if (x.within_s) {
      r.met = seen_[i];
      r.observed = seen_[i] ? observed_[i]
                            : (holds(x, *watch_, now_what), now_what) + " (by " +
                                  fixed(*x.within_s, 1) + " s: not met)";
    } else {
      r.met = holds(x, *watch_, now_what);
      r.observed = now_what + " at the end";
    }
    out.push_back(std::move(r));
  }
  return out;
}

std::vector<Touch> Judge::touches() const {
  std::vector<Touch> out;
  for (std::size_t i = 0; i < watch_->touched.size(); ++i) {
    out.push_back({watch_->touched[i], watch_->touched_at[i]});
  }
  return out;
}

std::vector<Fall> Judge::falls() const { return watch_->fell; }

}  // namespace osm::sim
