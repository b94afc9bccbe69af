// thesis §4.7.1 "Touch-Tracking Processes": touch as a source of object locations.
//
// TouchTracker (one per object schema): while the grasp detector reports a grasp of its object,
// it writes the hand's grasp point as `touch_location` every tick and `held` = true (false when
// the grasp ends); otherwise it claims the contact and collision points the detectors report
// that are nearer its object's location than any other object's (within `claim_contact`), and
// above the table surface, as `touch_location` (the object's centre taken half way down from
// the contact, as vision's location is the centre).
// ProvisionalTouchTracker: started unbound by the grasp detector for a grasp of no known object
// (or one detached from its object, §4.8) — the thesis's provisional mode (§4.7.2); once the
// grasp has lasted `grasp_persist` (a detached grasp at once: it was real), it requests a new
// object schema and binds itself to it, and the grasp detector makes the grasp that object's
// (whose own touch tracker then follows the hand); it ends with the grasp. A shorter grasp is
// noise: it ends with a failure.
#include "behaviors/belief_read.hpp"
#include "behaviors/class_names.hpp"
#include "behaviors/trisk.hpp"
#include "engine/core/awaitables.hpp"

namespace osm::behaviors {
namespace {

Behavior TouchTracker(ProcessRef self, Trisk* t) {
  Tick read = self.now();
  bool held = false;
  for (;;) {
    const SchemaId me = self.binding(0);
    const Trisk::Grasp& g = t->grasp();
    if (g.holding && g.target == me) {
      if (!held) self.write(me, kHeld, true);
      held = true;
      self.write(me, kTouchLocation, point_value(g.point));
    } else {
      if (held) self.write(me, kHeld, false);
      held = false;
      for (ProcessId source : t->ids().contact_sources) {
        const InteractionHistory* h = self.belief().unbound_history(source);
        if (h == nullptr) continue;
        for (const Field<Vector> field : {kContact, kCollision}) {
          for (const HistoryEntry* e : h->since(field, read + 1)) {
            const auto p = point_of(value_in(e, field));
            if (!p || p->z() <= t->actions.table_surface) continue;  // the table's
            if (nearest_object(self.belief(), *p, t->actions.claim_contact) == me) {
              const double support = support_of(self.belief(), me);
              const Eigen::Vector3d centre(p->x(), p->y(), support + (p->z() - support) / 2);
              self.write(me, kTouchLocation, point_value(centre));
            }
          }
        }
      }
    }
    read = self.now();
    co_await next_tick();
  }
}

Behavior ProvisionalTouchTracker(ProcessRef self, Trisk* t) {
  const SimTime tick = self.engine().tick_period();
  const Trisk::Grasp& g = t->grasp();
  while (g.holding && g.target == kNoSchema && self.binding(0) == kNoSchema) {
    if (g.detached || (self.now() - g.since) * tick >= t->actions.grasp_persist) {
      const SchemaId made = self.request_schema(SchemaType::Object, "obj", kObjectCoordination);
      self.engine().rebind(self.id(), 0, made);
    }
    co_await next_tick();
  }
  if (self.binding(0) == kNoSchema) co_return Outcome::failure("the grasp did not last");
  const SchemaId me = self.binding(0);
  while (g.holding && (g.target == kNoSchema || g.target == me)) co_await next_tick();
  co_return Outcome::success();
}

}  // namespace

void define_touch_tracking(Trisk& t, TriskStart&) {
  define(
      t,
      {.name = kTouchTracker, .kind = ProcessKind::Sensory, .slots = {{"obj", SchemaType::Object}}},
      TouchTracker);
  define(t,
         {.name = kProvisionalTouchTracker,
          .kind = ProcessKind::Sensory,
          .slots = {{"obj", SchemaType::Object}}},
         ProvisionalTouchTracker);
}

}  // namespace osm::behaviors
