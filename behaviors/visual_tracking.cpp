// thesis §4.7.2 "Initial Segmentation", "Visual Trackers": the always-on segmentation process
// and the visual trackers. Segmentation reports the regions of each new frame in its history and
// gives every unclaimed region outside the occlusion zone a new tracker. A tracker is
// provisional until its region has lasted `persist`; then it requests an object schema and binds
// to it, and from then on writes its region's position, size, extent and colour, each stamped with
// its tick. Held, its object is looked for where the hand is; pushed, where the push left it. In the occlusion zone it takes no new data; unseen in view for `lost_after`, it writes
// that its object's visual position is unknown.
#include <algorithm>

#include "behaviors/belief_read.hpp"
#include "behaviors/class_names.hpp"
#include "behaviors/trisk.hpp"
#include "engine/core/awaitables.hpp"

namespace osm::behaviors {
namespace {

vision::OcclusionZone current_zone(const Trisk& t) {
  const Schema* arm = t.engine.belief().schema(t.ids().arm_schema);
  const Vector* v = arm ? arm->history.value(kImageZone) : nullptr;
  const double margin =
      t.config.occlusion_margin_px * pixel_scale(t.robot.camera.intrinsics().width);
  return v ? vision::zone_from(*v, margin) : vision::OcclusionZone{};
}

Behavior Segmentation(ProcessRef self, Trisk* t) {
  vision::Vision& vision = t->vision_to_write(self);
  for (;;) {
    if (vision.has_new_frame() && vision.update(current_zone(*t))) {
      Vector regions;  // cx, cy, area, colour per region
      for (const vision::Sighting& s : vision.sightings()) {
        regions.insert(regions.end(),
                       {s.region.cx, s.region.cy, double(s.region.area), double(s.region.color)});
      }
      self.write_own(kRegions, std::move(regions));
      const std::vector<int> fresh = vision.unclaimed();
      for (int i : fresh) {
        vision.add_track(self.engine().instantiate(kVisualTracker, {kNoSchema}), i);
      }
    }
    co_await next_tick();
  }
}

// Takes the tracker's track out of the segmentation module however the tracker ends.
struct TrackLease {
  vision::Vision& vision;
  ProcessId id;
  ~TrackLease() { vision.remove_track(id); }
};

// Each tracker writes its own track only (the module's functions take its process id).
Behavior VisualTracker(ProcessRef self, Trisk* t) {
  const TrackLease lease{t->vision_to_write(self), self.id()};
  const PerceptionConfig& cfg = t->config;
  const SimTime tick = self.engine().tick_period();
  // Provisional: the region must persist.
  for (;;) {
    co_await next_frame(t, t->vision().frame_tick());
    const vision::Track* track = t->vision().track(self.id());
    if (track == nullptr) co_return Outcome::failure("lost its track");
    if ((t->vision().frame_tick() - track->seen) * tick > cfg.persist / 2) {
      co_return Outcome::failure("transient region");
    }
    if ((track->seen - track->born) * tick >= cfg.persist) break;
  }
  const SchemaId obj = self.request_schema(SchemaType::Object, "obj", kObjectCoordination);
  self.engine().rebind(self.id(), 0, obj);
  Tick written = -1, expected = -1;  // the newest sighting written; push expectation taken
  bool unknown = false;
  for (;;) {
    const vision::Track* track = t->vision().track(self.id());
    const vision::Region& r = track->last.region;
    // §4.7.2: in the hand, the object is where the hand is; look for it there once it is let go.
    const Schema* schema = self.belief().schema(obj);
    const bool held = schema && schema->history.is_true(kHeld);
    if (held) {
      if (const auto at = point_of(schema->history.value(kLocation))) {
        lease.vision.expect_at(self.id(), {at->x(), at->y(), track->last.table.z()});
      }
    }
    // Pushed: the object is where the push left it until it is seen again.
    const HistoryEntry* pushed = schema ? schema->history.latest(kPushedTo) : nullptr;
    if (pushed && pushed->tick > expected && pushed->tick > track->seen) {
      if (const auto to = point_of(schema->history.value(kPushedTo))) {
        lease.vision.expect_at(self.id(), {to->x(), to->y(), track->last.table.z()});
      }
      expected = pushed->tick;
    }
    lease.vision.set_support(self.id(), support_of(self.belief(), obj));
    if (track->seen > written) {
      written = track->seen;
      unknown = false;
      self.write(obj, kVisualPosition, Vector{r.cx, r.cy});
      self.write(obj, kVisualSize, double(r.area));
      self.write(obj, kVisualExtent, Vector{double(r.x1 - r.x0 + 1), double(r.y1 - r.y0 + 1)});
      self.write(obj, kVisualColor, t->colors.name(r.color));
    } else if (!unknown && !held && (self.now() - track->seen) * tick >= cfg.lost_after) {
      // Unseen where the camera now looks, and not behind the arm: the zone is tested at where
      // the object's place is in this frame (the camera may have turned since it was seen).
      const auto px = t->vision().image_point(track->last.table);
      if (px && !t->vision().zone().contains(*px, 0.5 * std::max(r.x1 - r.x0, r.y1 - r.y0))) {
        unknown = true;
        self.write_unknown(obj, kVisualPosition);
      }
    }
    co_await next_frame(t, t->vision().frame_tick());
  }
}

}  // namespace

void define_visual_tracking(Trisk& t, TriskStart&) {
  define(t, {.name = kSegmentation, .kind = ProcessKind::Sensory}, Segmentation);
  define(t,
         {.name = kVisualTracker,
          .kind = ProcessKind::Sensory,
          .slots = {{"obj", SchemaType::Object}}},
         VisualTracker);
}

}  // namespace osm::behaviors
