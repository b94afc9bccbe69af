// thesis §4.7.3 "Other Motor and Sensory Processes": the neck looks down at the table when the
// robot needs to see objects, and forward at the person when it is spoken to or speaking.
// LookAtTable (always on, low priority) keeps the camera on the table whenever it holds the neck;
// LookAtPerson (higher priority) takes the neck, and holds it `attend_person` after it faces the
// person or after the last thing heard or said, whichever is later (Hearing's `heard` and
// Speaking's `said` histories). Hearing writes each utterance to its history and attends to the
// speaker; Speaking says, in order, what Language's history asks to `say`, once the robot faces
// the person. While the camera is off the table nothing there is
// in view, so no tracker takes its object for gone.
#include <cmath>
#include <deque>

#include "behaviors/belief_read.hpp"
#include "behaviors/class_names.hpp"
#include "behaviors/trisk.hpp"
#include "engine/core/awaitables.hpp"

namespace osm::behaviors {
namespace {

bool facing(const hal::Arm& neck, const std::array<double, 2>& pose) {
  const std::vector<double>& q = neck.positions();
  return std::abs(q[0] - pose[0]) < 0.03 && std::abs(q[1] - pose[1]) < 0.03;
}

Behavior TurnNeck(ProcessRef, Trisk* t, std::array<double, 2> pose) {
  const hal::CommandState& c = t->robot.neck.move_joints({pose[0], pose[1]}, milliseconds(800));
  while (c.running()) co_await next_tick();
  if (!c.done()) co_return Outcome::failure("the neck did not turn: " + c.reason);
  co_return Outcome::success();
}

Behavior LookAtTable(ProcessRef self, Trisk* t) {
  for (;;) {
    if (!facing(t->robot.neck, hal::kLookAtTable)) {  // at the start, or after the person
      const std::array<double, 2> table = hal::kLookAtTable;
      const Outcome turned = co_await TurnNeck(self, t, table);
      if (!turned.ok()) co_return turned;
    }
    co_await next_tick();
  }
}

// When the person was last attended to: the latest of `since`, the last thing heard and the
// last thing said.
Tick last_attended(const Trisk& t, const BeliefContext& b, Tick since) {
  for (auto [process, field] :
       {std::pair{t.ids().hearing, kHeard}, std::pair{t.ids().speaking, kSaid}}) {
    const InteractionHistory* h = b.unbound_history(process);
    const HistoryEntry* e = h ? h->latest(field) : nullptr;
    if (e) since = std::max(since, e->tick);
  }
  return since;
}

Behavior LookAtPerson(ProcessRef self, Trisk* t) {
  const std::array<double, 2> person = hal::kLookAtPerson;
  const Outcome turned = co_await TurnNeck(self, t, person);
  if (!turned.ok()) co_return turned;
  const Tick faced = self.now();
  const Tick attend = t->config.attend_person / self.engine().tick_period();
  while (self.now() < last_attended(*t, self.belief(), faced) + attend) co_await next_tick();
  co_return Outcome::success();
}

void attend(ProcessRef self, const Trisk* t) {
  if (!self.engine().has_active(kLookAtPerson)) {
    self.engine().instantiate(kLookAtPerson, {}, t->config.look_at_person_priority);
  }
}

Behavior Hearing(ProcessRef self, Trisk* t) {
  for (;;) {
    for (std::string& utterance : t->robot.speech.heard()) {
      self.write_own(kHeard, std::move(utterance));
      attend(self, t);
    }
    co_await next_tick();
  }
}

// Says, in order, what Language's history asks to say.
Behavior Speaking(ProcessRef self, Trisk* t) {
  const SimTime tick = self.engine().tick_period();
  Tick read = -1;
  std::deque<std::string> to_say;  // asked, not yet said
  for (;;) {
    if (const InteractionHistory* h = self.belief().unbound_history(t->ids().language)) {
      for (const HistoryEntry* e : h->since(kSay, read + 1)) to_say.push_back(*value_in(e, kSay));
    }
    read = self.now();
    if (!to_say.empty()) {
      attend(self, t);
      const Tick asked = self.now();
      while (!facing(t->robot.neck, hal::kLookAtPerson) &&
             (self.now() - asked) * tick < seconds(2)) {
        co_await next_tick();
      }
      attend(self, t);  // keep facing the person while speaking
      t->robot.speech.say(to_say.front());
      self.write_own(kSaid, std::move(to_say.front()));
      to_say.pop_front();
    }
    co_await next_tick();
  }
}

}  // namespace

void define_looking(Trisk& t, TriskStart&) {
  using K = ProcessKind;
  define(t, {.name = kLookAtTable, .kind = K::Action, .resources = {"neck"}}, LookAtTable);
  define(t, {.name = kLookAtPerson, .kind = K::Action, .resources = {"neck"}}, LookAtPerson);
  define(t, {.name = kHearing, .kind = K::Sensory}, Hearing);
  define(t, {.name = kSpeaking, .kind = K::Sensory}, Speaking);
}

}  // namespace osm::behaviors
