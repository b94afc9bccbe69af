// thesis §4.8 "Coordination Processes", §4.7.2 "Categorization Processes", "Coordinate
// Transformation", §4.5.3: the processes of each object schema. Its coordination process starts
// the mean-shift process, the colour, shape and size categorisers, the coordinate transform and
// the touch tracker as soon as the schema exists (a visual or touch tracker created it), gives the
// mean-shift process the priority of the actions on its object, writes the reconciled location
// from vision and touch, detaches a grasp that vision contradicts (Interaction 5), and deletes
// the schema once its object has had an unknown visual position for `forget_after` (it left the
// table in view) while not in the hand.
// The categorisers write semi-stable categories (category_vote.hpp); the shape categoriser passes
// the object's region to the shape recognizer (§4.5.4). The coordinate transform turns the
// tracker's (or a confident mean-shift) pixel position into a place on the table, from the
// camera's pose in its body schema (on the plane of the object's `support`: the table, or the top
// of the object it was put on or is seen standing on), and takes no position from a region cut by
// the image's edge once the object has been located whole.
#include <algorithm>
#include <cmath>

#include "behaviors/belief_read.hpp"
#include "behaviors/category_vote.hpp"
#include "behaviors/class_names.hpp"
#include "behaviors/pose_value.hpp"
#include "behaviors/trisk.hpp"
#include "behaviors/vision/table_point.hpp"
#include "behaviors/vision/top_face.hpp"
#include "engine/core/awaitables.hpp"

namespace osm::behaviors {
namespace {

Behavior ObjectCoordination(ProcessRef self, Trisk* t) {
  const SchemaId me = self.binding(0);
  const ProcessId mean_shift = self.spawn(kMeanShift, {me});
  self.spawn(kColorCategorizer, {me});
  self.spawn(kShapeCategorizer, {me});
  self.spawn(kSizeCategorizer, {me});
  self.spawn(kCoordinateTransform, {me});
  self.spawn(kTouchTracker, {me});
  const SimTime tick = self.engine().tick_period();
  Tick located = -1;
  for (;;) {
    const Schema* s = self.belief().schema(me);
    const HistoryEntry* seen = s->history.latest(kVisualLocation);
    const HistoryEntry* touched = s->history.latest(kTouchLocation);
    const HistoryEntry* held = s->history.latest(kHeld);
    const bool holding = s->history.is_true(kHeld);
    const Tick touched_at = touched ? touched->tick : 0;  // (entries move when one is written)
    // §4.8: one reconciled location — touch while the hand holds the object, else the newest of
    // vision and touch. Vision newer than the grasp and far from the hand while the hand is
    // still at the table means the hand holds something else (Interaction 5): it writes
    // `not_in_hand`, the grasp detector takes the grasp from this object, and a provisional
    // touch tracker makes a schema for what it holds.
    const HistoryEntry* use = nullptr;
    bool tell_not_in_hand = false;  // (written last: a write moves the entries read above)
    if (holding && touched) {
      const auto hand = point_of(value_in(touched, kTouchLocation));
      const auto eye = point_of(value_in(seen, kVisualLocation));
      if (eye && seen->tick > held->tick && hand->z() < t->actions.approach_height / 2 &&
          (*eye - *hand).head<2>().norm() > t->actions.disagree && t->grasp().target == me) {
        const HistoryEntry* told = s->history.latest(kNotInHand);
        tell_not_in_hand = !told || told->tick < t->grasp().since;
        use = seen;
      } else {
        use = touched;
      }
    } else if (seen || touched) {
      use = !touched || (seen && seen->tick >= touched->tick) ? seen : touched;
    }
    const Vector* at =
        use ? value_in(use, use == seen ? kVisualLocation : kTouchLocation) : nullptr;
    if (at && use->tick > located) {
      located = use->tick;
      self.write(me, kLocation, *at);
    }
    if (tell_not_in_hand) self.write(me, kNotInHand, true);
    // §4.8: the mean-shift processes compete with the priority of the actions on their object.
    double acting = 0;
    for (ProcessId pid : s->processes) {
      const Process* p = self.engine().process(pid);
      if (p && p->cls->kind == ProcessKind::Action) acting = std::max(acting, p->priority);
    }
    if (const Process* m = self.engine().process(mean_shift); m && m->priority != acting) {
      self.engine().set_priority(mean_shift, acting);
    }
    const HistoryEntry* position = s->history.latest(kVisualPosition);
    const bool unknown = position && !value_in(position, kVisualPosition);
    const Tick evidence = std::max(position ? position->tick : 0, touched_at);
    if (unknown && !holding && (self.now() - evidence) * tick >= t->config.forget_after) {
      // The object has left; this process ends with it.
      self.engine().delete_schema(me, Failure::cancelled(std::string(kObjectGone), kNotWhereSeen));
    }
    co_await next_frame(t, t->vision().frame_tick());
  }
}

// A categoriser (§4.7.2): each new entry of the object's `observed` field, named by `name_of`,
// is a vote; the settled category is written as `category`.
template <FieldValue T, typename NameOf>
Behavior Categorize(ProcessRef self, Trisk* t, Field<T> observed, Field<std::string> category,
                    NameOf name_of) {
  const SchemaId me = self.binding(0);
  CategoryVote vote(static_cast<std::size_t>(t->config.category_window), t->config.category_switch);
  Tick read = -1;
  for (;;) {
    const HistoryEntry* e = self.belief().schema(me)->history.latest(observed);
    const T* value = value_in(e, observed);
    if (value && e->tick > read) {
      read = e->tick;
      if (const auto settled = vote.observe(name_of(*value))) {
        self.write(me, category, *settled);
      }
    }
    co_await next_frame(t, t->vision().frame_tick());
  }
}

Behavior ColorCategorizer(ProcessRef self, Trisk* t) {
  return Categorize(self, t, kVisualColor, kColor, [](const std::string& v) { return v; });
}

// §5.2: the size category from the width the coordinate transform measured — "large" from
// `large_width` up, else "small".
Behavior SizeCategorizer(ProcessRef self, Trisk* t) {
  return Categorize(self, t, kVisualWidth, kSize, [t](double width) {
    return std::string(width >= t->config.large_width ? "large" : "small");
  });
}

// The visual tracker bound to the schema, if it has one.
ProcessId tracker_of(const Engine& engine, SchemaId schema) {
  const Schema* s = engine.belief().schema(schema);
  if (s == nullptr) return kNoProcess;
  for (ProcessId pid : s->processes) {
    const Process* p = engine.process(pid);
    if (p && p->cls->name == kVisualTracker) return pid;
  }
  return kNoProcess;
}

// What the newest view of the object's top says of its shape (the coordinate transform writes
// `visual_sides` and `visual_squareness` from the lit top, top_face.hpp): Unknown unless both
// are of the frame before `frame` or later.
vision::TopShape top_shape(const Schema& s, const PerceptionConfig& config, Tick since) {
  const HistoryEntry* sides = s.history.latest(kVisualSides);
  if (sides == nullptr || sides->tick < since) return vision::TopShape::Unknown;
  const double side_share = *value_in(sides, kVisualSides);
  if (side_share < config.sides_seen) return vision::TopShape::None;
  const HistoryEntry* square = s.history.latest(kVisualSquareness);
  if (square == nullptr || square->tick < since) return vision::TopShape::Unknown;
  return vision::top_shape(side_share, *value_in(square, kVisualSquareness), config.sides_seen,
                           config.square_top);
}

// Passes the object's region to the shape recognizer, with what its top shows, when its tracker
// claimed one outside the occlusion zone in the newest frame — every such frame until a shape is
// settled, then only when the region's size or extent has changed by a fifth since it was last
// recognised (a shape does not change while its silhouette does not) — and writes the settled
// shape.
Behavior ShapeCategorizer(ProcessRef self, Trisk* t) {
  const SchemaId me = self.binding(0);
  CategoryVote vote(static_cast<std::size_t>(t->config.category_window), t->config.category_switch);
  vision::Region recognised;
  auto changed = [&](const vision::Region& r) {
    auto apart = [](double a, double b) { return std::abs(a - b) > 0.2 * std::max(a, b); };
    return apart(r.area, recognised.area) || apart(r.x1 - r.x0, recognised.x1 - recognised.x0) ||
           apart(r.y1 - r.y0, recognised.y1 - recognised.y0);
  };
  Tick previous_frame = -1;
  for (;;) {
    const vision::Track* track = t->vision().track(tracker_of(self.engine(), me));
    const bool fresh = track && track->seen == t->vision().frame_tick() && !track->last.occluded;
    // (Its top hidden by what stands on it, what shows tells nothing of its shape.)
    const bool covered = fresh && vision::top_covered(t->vision().segmenter(), track->last.region,
                                                      t->config.top_hidden);
    if (fresh && !covered && (vote.current().empty() || changed(track->last.region))) {
      recognised = track->last.region;
      const vision::TopShape top = top_shape(*self.belief().schema(me), t->config, previous_frame);
      const vision::ShapeGuess guess =
          t->shapes.recognize(t->vision().segmenter().boundary(track->last.region), top);
      if (const auto settled = vote.observe(guess.label)) self.write(me, kShape, *settled);
    }
    previous_frame = t->vision().frame_tick();
    co_await next_frame(t, t->vision().frame_tick());
  }
}

// §4.5.3, §4.7.2: while it holds the mean-shift module, follows its object: the template comes
// from the object's tracker's region (fresh, outside the occlusion zone) when it first gets the
// module or after losing the object; each frame it writes the position and its confidence.
Behavior MeanShift(ProcessRef self, Trisk* t) {
  const SchemaId me = self.binding(0);
  bool following = false;
  Tick template_at = -1;
  for (;;) {
    co_await next_frame(t, t->vision().frame_tick());
    const hal::Frame* frame = t->robot.camera.frame(t->vision().frame_tick() - 1);
    if (frame == nullptr) continue;
    // Suspended since it set its template: the module was another object's meanwhile.
    if (self.process().resumed_at > template_at) following = false;
    if (!following) {
      const vision::Track* track = t->vision().track(tracker_of(self.engine(), me));
      if (track && track->seen == t->vision().frame_tick() && !track->last.occluded) {
        t->mean_shift.set_template(*frame, track->last.region);
        template_at = self.now();
        following = true;
      }
      continue;
    }
    const vision::MeanShiftResult r = t->mean_shift.track(*frame);
    self.write(me, kMeanshiftConfidence, r.confidence);
    if (!r.ok) {
      following = false;
      continue;
    }
    self.write(me, kMeanshiftPosition, Vector{r.x, r.y});
  }
}

// How high an object's top is above its support: as vision measured it where its foot showed, or
// as a tap felt it; else the median of what was measured of the objects whose shape and size
// categories are its own (the other large circles on the board).
std::optional<double> measured_height(const BeliefContext& b, SchemaId me) {
  auto own = [&](SchemaId s) {
    const auto seen = number_of(b, s, kVisualHeight);
    return seen ? seen : number_of(b, s, kTouchHeight);
  };
  if (const auto h = own(me)) return h;
  const Schema* s = b.schema(me);
  const std::string* shape = s->history.value(kShape);
  const std::string* size = s->history.value(kSize);
  if (!shape || !size) return std::nullopt;
  std::vector<double> kind;
  for (const auto& [id, other] : b.schemas()) {
    if (id == me || other.type != SchemaType::Object) continue;
    const std::string* o_shape = other.history.value(kShape);
    const std::string* o_size = other.history.value(kSize);
    if (!o_shape || !o_size || *o_shape != *shape || *o_size != *size) continue;
    if (const auto h = own(id)) kind.push_back(*h);
  }
  if (kind.empty()) return std::nullopt;
  std::nth_element(kind.begin(), kind.begin() + static_cast<std::ptrdiff_t>(kind.size() / 2),
                   kind.end());
  return kind[kind.size() / 2];
}

// The last view of a flat top: where it located the object, and where its region's box centre
// (a mean-shift position is a box's centre) fell on the plane of that height, seen from where the
// camera was then (the neck may have turned since).
struct TopView {
  Eigen::Vector3d box;
  Eigen::Vector3d at;
};

// What CoordinateTransform reads for a new position of the object in the image.
struct Sighting {
  Eigen::Vector2d position;  // the region's (tracker) or the window's (mean shift) centre
  double extent_x;           // its width in the image (pixels)
  bool from_tracker;         // the tracker's region of this frame, not mean shift's window
  hal::Pose cam;             // the camera's pose when it was seen
  double support;            // the height it rests at
};

// The object located, measured and turned from a sighting: by its flat top when one shows, else
// moved as far as its box moved since the last top, else from its silhouette (table_point.hpp).
void locate(ProcessRef self, Trisk* t, SchemaId me, Sighting seen, const vision::Track* track,
            std::optional<TopView>& last_top) {
  const hal::Intrinsics intr = t->robot.camera.intrinsics();
  const hal::Pose& cam = seen.cam;
  const Eigen::Vector2d& position = seen.position;
  const double extent_x = seen.extent_x;
  const bool from_tracker = seen.from_tracker;
  double support = seen.support;
  // The region of this frame, unoccluded: its top, where the colour shows it.
  const vision::Region* region =
      from_tracker && track && track->seen == t->vision().frame_tick() && !track->last.occluded
          ? &track->last.region
          : nullptr;
  const vision::Segmenter& segmenter = t->vision().segmenter();
  const std::optional<vision::TopFace> top =
      region ? vision::top_face(segmenter, *region) : std::nullopt;
  // A top hidden by an object standing on it shows a few corners at most: located by them,
  // but its outline is not its top's.
  const bool covered = region && vision::top_covered(segmenter, *region, t->config.top_hidden);
  if (top && !covered) self.write(me, kVisualSides, top->side_share);
  // A flat top above shaded sides (a ball, lit all over, has none): the object is located,
  // measured and turned by it.
  const bool flat = top && top->side_share >= t->config.sides_seen;
  if (flat) {
    if (const auto h = vision::top_height(segmenter, *region, intr, cam, support)) {
      self.write(me, kVisualHeight, h->height);
      // Seen standing on a pile (a person's, or one the robot did not make): what it stands
      // on, from the pixels — the plane it is located on from now on. (In the hand it stands on
      // nothing: what shows below it is what it is carried over.)
      if (std::abs(h->support - support) > t->config.pile_seen &&
          !self.belief().schema(me)->history.is_true(kHeld)) {
        support = h->support;
        self.write(me, kSupport, support);
      }
    }
  }
  // The top's height: measured by eye or felt by a tap; never measured (its foot always
  // hidden), that of the objects of its kind that were, else its width; without a flat top,
  // the centre from the silhouette's width (table_point.hpp).
  const std::optional<double> height = measured_height(self.belief(), me);
  const std::optional<double> width = number_of(self.belief(), me, kVisualWidth);
  const double h = height ? *height : width.value_or(0.0);
  std::optional<Eigen::Vector3d> p;
  if (flat && (height || width)) {
    if (const auto on_top = hal::on_plane(intr, cam, top->pixel, support + h)) {
      p = Eigen::Vector3d(on_top->x(), on_top->y(), support + h / 2);
      const Eigen::Vector2d box(region->x0 + region->x1, region->y0 + region->y1);
      if (const auto box_at = hal::on_plane(intr, cam, box / 2, p->z())) {
        last_top = TopView{*box_at, *p};
      }
    }
  } else if (last_top) {
    // Followed by mean shift (or seen without its top): moved as far as its box's centre
    // moved, at its middle height.
    const auto now = hal::on_plane(intr, cam, position, last_top->at.z());
    if (now) p = last_top->at + (*now - last_top->box);
  } else {
    p = vision::table_point(intr, cam, position.x(), position.y(), extent_x, support);
  }
  if (p) self.write(me, kVisualLocation, Vector{p->x(), p->y(), p->z()});
  if (flat && !covered) {
    if (const auto o = vision::top_outline(segmenter, *region, intr, cam, support + h)) {
      self.write(me, kVisualYaw, o->yaw);
      self.write(me, kVisualWidth, o->width);
      self.write(me, kVisualLength, o->length);
      self.write(me, kVisualSquareness, o->squareness);
    }
  } else if (region && p && !covered) {
    if (const auto f = vision::table_footprint(intr, cam, segmenter.boundary(*region), p->z())) {
      self.write(me, kVisualYaw, f->yaw);
      self.write(me, kVisualWidth, f->width);
    }
  }
}

Behavior CoordinateTransform(ProcessRef self, Trisk* t) {
  const SchemaId me = self.binding(0);
  Tick read = -1;
  bool seen_whole = false;  // located from a region the image's edge did not cut
  std::optional<TopView> last_top;
  for (;;) {
    const Schema* s = self.belief().schema(me);
    const Schema* camera = self.belief().schema(t->ids().camera_schema);
    // The mean-shift position, when it is of this frame and confident, else the tracker's.
    const HistoryEntry* visual = s->history.latest(kVisualPosition);
    const HistoryEntry* e = visual;
    const HistoryEntry* ms = s->history.latest(kMeanshiftPosition);
    const HistoryEntry* conf = s->history.latest(kMeanshiftConfidence);
    if (ms && conf && ms->tick == self.now() && conf->tick == ms->tick &&
        *value_in(conf, kMeanshiftConfidence) >= t->config.meanshift_trusted) {
      e = ms;
    }
    const Vector* px = value_in(e, kVisualPosition);
    const Vector* pose = camera ? camera->history.value(kPose) : nullptr;
    const Vector* extent = s->history.value(kVisualExtent);
    // A region cut by the image's edge (the neck turning away, the object leaving the view) has
    // its centroid pulled inside: once the object has been located whole, such a region does not
    // move it (one that only ever shows cut at the edge is located as it shows).
    const hal::Intrinsics intr = t->robot.camera.intrinsics();
    const vision::Track* track = t->vision().track(tracker_of(self.engine(), me));
    // (Mean shift's window, of the region's extent about its position, is cut the same way.)
    const auto at_edge = [&](double x0, double y0, double x1, double y1) {
      return x0 <= 0 || y0 <= 0 || x1 >= intr.width - 1 || y1 >= intr.height - 1;
    };
    const bool cut = (e == visual && track &&
                      at_edge(track->last.region.x0, track->last.region.y0, track->last.region.x1,
                              track->last.region.y1)) ||
                     (e == ms && px && extent && extent->size() >= 2 &&
                      at_edge((*px)[0] - (*extent)[0] / 2, (*px)[1] - (*extent)[1] / 2,
                              (*px)[0] + (*extent)[0] / 2, (*px)[1] + (*extent)[1] / 2));
    if (px && pose && extent && e->tick > read && !(cut && seen_whole)) {
      seen_whole = seen_whole || (e == visual && !cut);
      read = e->tick;
      // (Copied: a write moves the history's entries.)
      const Eigen::Vector2d position((*px)[0], (*px)[1]);
      const double extent_x = (*extent)[0];
      const bool from_tracker = e == visual;
      const hal::Pose cam = pose_of(*pose);
      const double support = support_of(self.belief(), me);
      locate(self, t, me, {position, extent_x, from_tracker, cam, support}, track, last_top);
    }
    co_await next_frame(t, t->vision().frame_tick());
  }
}

}  // namespace

void define_object_schemas(Trisk& t, TriskStart&) {
  define(t,
         {.name = kObjectCoordination,
          .kind = ProcessKind::Coordination,
          .slots = {{"obj", SchemaType::Object}}},
         ObjectCoordination);
  define(t,
         {.name = kColorCategorizer,
          .kind = ProcessKind::Sensory,
          .slots = {{"obj", SchemaType::Object}}},
         ColorCategorizer);
  define(t,
         {.name = kShapeCategorizer,
          .kind = ProcessKind::Sensory,
          .slots = {{"obj", SchemaType::Object}}},
         ShapeCategorizer);
  define(t,
         {.name = kSizeCategorizer,
          .kind = ProcessKind::Translation,
          .slots = {{"obj", SchemaType::Object}}},
         SizeCategorizer);
  define(t,
         {.name = kMeanShift,
          .kind = ProcessKind::Sensory,
          .slots = {{"obj", SchemaType::Object}},
          .resources = {"meanshift"}},
         MeanShift);
  define(t,
         {.name = kCoordinateTransform,
          .kind = ProcessKind::Translation,
          .slots = {{"obj", SchemaType::Object}}},
         CoordinateTransform);
}

}  // namespace osm::behaviors
