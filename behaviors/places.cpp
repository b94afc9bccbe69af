// thesis §3.3.3 (location schemas), §4.9 ("move the red block to the left of the green block"):
// places the person names.
//
//  - A place is a location schema labelled with its relation (`left_of`, `right_of`, `behind`,
//    `in_front_of`, `beside`, `on`) or direction (`left`, `right`, `forward`, `back`); its
//    coordination process keeps it while something is bound to it.
//  - Locate(place, landmark, obj), a sensory process: once the landmark has a location, writes
//    the place's `location` — `place_distance` (15 cm; `beside` 11.5) from the landmark in the
//    named direction, from the robot's point of view (x away from the robot, y to its left);
//    `away_from` twice that on the landmark's far side from the object. Where another object is
//    there (a Token Test board), the nearest free spot a little further out or to either side
//    (place_spot). For a bare direction the landmark is the object itself, at the moment it is
//    located: "to the left" of where it was. `on` is the landmark's own location: LowerToRest then
//    lowers the object until it rests on the landmark's top. `where_it_was` ("now put it back") is
//    where the object rested when the hand last lifted or pushed it (its `moved_from`), the object
//    its own landmark.
//  - LowerAt(obj, place): [IsGrasping(obj)] [IsGrasping(obj), LiftUp(obj), Weigh(obj)]
//    [IsGrasping(obj), CarryTo(obj, place)] [LowerToRest(obj)] → HeldAt(obj, place)
//  - PutAt(obj, place): [HeldAt(obj, place)] [LetGo(obj)] → AtLocation(obj, place)
//  - Move(obj, place, landmark): [Locate(place, landmark, obj)] [AtLocation(obj, place)]
//    [RetractHome]
//  - LocateBetween(place, landmark, other): half way between the two, once both are located;
//    MoveBetween(obj, place, landmark, other): [LocateBetween(place, landmark, other)]
//    [AtLocation(obj, place)] [RetractHome] — "put x between the y and the z".
//  - TouchWith(obj, place, landmark): [Locate(place, landmark, obj)] [HeldAt(obj, place)]
//    [IsGrasping(obj), LiftUp(obj)] [IsGrasping(obj), CarryBack(obj)] [PutDown(obj)]
//    [LetGo(obj)] [RetractHome] — "touch the landmark with obj", the place `on` it: obj is picked
//    up, lowered until it rests on the landmark's top (felt at the fingertips: the touch),
//    lifted again and put back where it was grasped (a token that slipped and was grasped
//    again: where it was grasped again). On a full board there is no room to put obj down
//    against the landmark.
//  - MoveUnder(obj, place, landmark, aside, top): [Locate(place, landmark, obj), Locate(aside,
//    landmark, landmark)] [AtLocation(landmark, aside)] [AtLocation(obj, place)] [RetractHome]
//    [Locate(top, obj, landmark)] [AtLocation(landmark, top)] [RetractHome] — "put obj under the
//    landmark": the landmark comes off (put down beside where it was), obj goes where it was (the
//    place `on` it, located before it moves), and the landmark onto obj (the place `on` obj,
//    located once obj is there and the hand is out of the camera's way: located at once, it was
//    where obj was seen coming out of the hand, 2 cm off, and the landmark went down beside it).
//    — the verb "move" / "put": what the person asks for.
#include <array>
#include <map>
#include <optional>
#include <span>

#include "behaviors/belief_read.hpp"
#include "behaviors/class_names.hpp"
#include "behaviors/trisk.hpp"

namespace osm::behaviors {

std::optional<Eigen::Vector2d> place_direction(const std::string& label) {
  static const std::map<std::string, Eigen::Vector2d> kDirections = {
      {"left_of", {0, 1}}, {"left", {0, 1}}, {"right_of", {0, -1}},    {"right", {0, -1}},
      {"behind", {1, 0}},  {"back", {1, 0}}, {"in_front_of", {-1, 0}}, {"forward", {-1, 0}},
      {"beside", {0, 1}},  {"on", {0, 0}},   {"away_from", {0, 0}},    {"where_it_was", {0, 0}}};
  const auto it = kDirections.find(label);
  if (it == kDirections.end()) return std::nullopt;
  return it->second;
}

namespace {

// Whether no object schema but `moved`'s is within `clearance` of `spot` on the table.
bool free_spot(const BeliefContext& b, const Eigen::Vector2d& spot, SchemaId moved,
               double clearance) {
  for (const auto& [id, s] : b.schemas()) {
    if (s.type != SchemaType::Object || id == moved) continue;
    const auto at = location_of(b, id);
    if (at && (at->head<2>() - spot).norm() < clearance) return false;
  }
  return true;
}

// The first spot, `d` (+ a little further out) from `from` in direction `dir` (+ a little to
// either side), that no other object is within `place_clearance` of.
std::optional<Eigen::Vector2d> free_spot_along(const BeliefContext& b, const Trisk& t,
                                               const Eigen::Vector2d& from,
                                               const Eigen::Vector2d& dir, double d,
                                               std::span<const double> further, SchemaId moved) {
  const Eigen::Vector2d side(-dir.y(), dir.x());
  for (double out : further) {
    for (double across : {0.0, 0.04, -0.04, 0.08, -0.08}) {
      const Eigen::Vector2d spot = from + (d + out) * dir + across * side;
      if (free_spot(b, spot, moved, t.actions.place_clearance)) return spot;
    }
  }
  return std::nullopt;
}

// Where the place is, in the table plane: `place_distance` from the landmark in the relation's
// direction; "away from" twice that, on the landmark's far side from the object; "on" the
// landmark itself. On a full board the spot so far from one token is often another's: the
// nearest spot a little further out, then a little to either side, that no other object is
// within `place_clearance` of (the spot itself if none is). "Beside" is any side, nearer
// (`beside_distance`, 11.5 cm: people asking for "next to" allow 12–13): the free spot on the
// nearest ring round it that has one — its left first, then every 15° round either way — up to
// 7 cm further out (on a full board every spot 11.5 cm from a token in the middle can be
// another's), 1 cm more clear of the others than a spot along one side (between two neighbours
// a put token left no room for the fingers to take it again).
Eigen::Vector2d place_spot(const BeliefContext& b, const Trisk& t, const std::string& relation,
                           Eigen::Vector2d dir, SchemaId landmark, SchemaId moved) {
  const Eigen::Vector2d from = location_of(b, landmark)->head<2>();
  double d = t.actions.place_distance;
  if (relation == "on") return from;
  if (relation == "where_it_was") {  // "put it back": where it rested when last moved
    const auto rested = point_of(b, moved, kMovedFrom);
    return rested ? Eigen::Vector2d(rested->head<2>()) : from;
  }
  if (relation == "away_from") {
    const auto obj = location_of(b, moved);
    const Eigen::Vector2d off =
        obj ? Eigen::Vector2d(obj->head<2>() - from) : Eigen::Vector2d::Zero();
    dir = off.norm() > 1e-3 ? Eigen::Vector2d(off.normalized()) : Eigen::Vector2d(0, 1);
    d = 2 * t.actions.place_distance;
  }
  if (relation == "beside") {
    d = t.actions.beside_distance;
    // the nearest ring with room; on it its left first, then ever further round either way
    for (const double out : {0.0, 0.01, 0.02, 0.03, 0.04, 0.05, 0.06, 0.07}) {
      for (int k = 0; k < 24; ++k) {
        const double turn = (k + 1) / 2 * (k % 2 == 1 ? 1 : -1) * M_PI / 12;
        const Eigen::Vector2d side = Eigen::Rotation2Dd(turn) * dir;
        const Eigen::Vector2d spot = from + (d + out) * side;
        if (free_spot(b, spot, moved, t.actions.place_clearance + 0.01)) return spot;
      }
    }
  }
  constexpr std::array<double, 4> kFurther = {0.0, 0.03, 0.06, 0.09};
  return free_spot_along(b, t, from, dir, d, kFurther, moved).value_or(from + d * dir);
}

Behavior PlaceCoordination(ProcessRef self, Trisk*) {
  for (;;) {
    const Schema* me = self.belief().schema(self.binding(0));
    if (me == nullptr) co_return Outcome::success();
    if (me->processes.size() <= 1) {  // nothing needs the place any more
      self.engine().delete_schema(me->id, "no longer needed");
      co_return Outcome::success();
    }
    co_await next_tick();
  }
}

// Half way between the landmark and the other object, once both have a location.
Behavior LocateBetween(ProcessRef self, Trisk*) {
  const SchemaId place = self.binding(0);
  for (;;) {
    const auto a = location_of(self.belief(), self.binding(1));
    const auto b = location_of(self.belief(), self.binding(2));
    if (a && b) {
      const Eigen::Vector3d mid = (*a + *b) / 2;
      self.write(place, kLocation, Vector{mid.x(), mid.y(), mid.z()});
      co_return Outcome::success();
    }
    co_await next_tick();
  }
}

Behavior Locate(ProcessRef self, Trisk* t) {
  const SchemaId place = self.binding(0), landmark = self.binding(1), moved = self.binding(2);
  const std::string& relation = self.belief().schema(place)->label;
  const std::optional<Eigen::Vector2d> dir = place_direction(relation);
  if (!dir) co_return Outcome::failure("no such place: " + relation);
  for (;;) {
    if (const auto at = location_of(self.belief(), landmark)) {
      const Eigen::Vector2d spot = place_spot(self.belief(), *t, relation, *dir, landmark, moved);
      self.write(place, kLocation, Vector{spot.x(), spot.y(), at->z()});
      co_return Outcome::success();
    }
    co_await next_tick();
  }
}

}  // namespace

void define_places(Trisk& trisk, TriskStart& start) {
  if (start.planning == nullptr) return;  // places are planned to
  Planning& planning = *start.planning;
  define(trisk,
         {.name = kPlaceCoordination,
          .kind = ProcessKind::Coordination,
          .slots = {{"place", SchemaType::Location}}},
         PlaceCoordination);
  define(trisk,
         {.name = kLocate,
          .kind = ProcessKind::Sensory,
          .slots = {{"place", SchemaType::Location},
                    {"landmark", SchemaType::Object},
                    {"obj", SchemaType::Object}}},
         Locate);
  define(trisk,
         {.name = kLocateBetween,
          .kind = ProcessKind::Sensory,
          .slots = {{"place", SchemaType::Location},
                    {"landmark", SchemaType::Object},
                    {"other", SchemaType::Object}}},
         LocateBetween);
  const BindingSlot obj{"obj", SchemaType::Object}, place{"place", SchemaType::Location},
      landmark{"landmark", SchemaType::Object}, other{"other", SchemaType::Object};
  const std::vector<std::string> o = {"obj"};
  const std::vector<std::string> at_place = {"obj", "place"};
  planning.define(PlanFragmentClass{.name = kLowerAt,
                                    .slots = {obj, place},
                                    .steps = {{{kIsGrasping, o}},
                                              {{kIsGrasping, o}, {kLiftUp, o}, {kWeigh, o}},
                                              {{kIsGrasping, o}, {kCarryTo, at_place}},
                                              {{kLowerToRest, o}}},
                                    .effects = {{kHeldAt, at_place}}});
  planning.define(PlanFragmentClass{.name = kPutAt,
                                    .slots = {obj, place},
                                    .steps = {{{kHeldAt, at_place}}, {{kLetGo, o}}},
                                    .effects = {{kAtLocation, at_place}}});
  planning.define(PlanFragmentClass{.name = kMove,
                                    .slots = {obj, place, landmark},
                                    .steps = {{{kLocate, {"place", "landmark", "obj"}}},
                                              {{kAtLocation, {"obj", "place"}}},
                                              {{kRetractHome, {}}}}});
  planning.define(PlanFragmentClass{.name = kMoveBetween,
                                    .slots = {obj, place, landmark, other},
                                    .steps = {{{kLocateBetween, {"place", "landmark", "other"}}},
                                              {{kAtLocation, {"obj", "place"}}},
                                              {{kRetractHome, {}}}}});
  // "Put the blue circle under the white square": the square off, the circle where it was, the
  // hand out of the way while the circle is seen where it came to rest, the square onto it.
  planning.define(PlanFragmentClass{
      .name = kMoveUnder,
      .slots =
          {obj, place, landmark, {"aside", SchemaType::Location}, {"top", SchemaType::Location}},
      .steps = {
          {{kLocate, {"place", "landmark", "obj"}}, {kLocate, {"aside", "landmark", "landmark"}}},
          {{kAtLocation, {"landmark", "aside"}}},
          {{kAtLocation, {"obj", "place"}}},
          {{kRetractHome, {}}},
          {{kLocate, {"top", "obj", "landmark"}}},
          {{kAtLocation, {"landmark", "top"}}},
          {{kRetractHome, {}}}}});
  // "Touch the blue circle with the red square": the square lowered onto the circle until it
  // rests there, lifted again and put back where it was.
  planning.define(PlanFragmentClass{.name = kTouchWith,
                                    .slots = {obj, place, landmark},
                                    .steps = {{{kLocate, {"place", "landmark", "obj"}}},
                                              {{kHeldAt, at_place}},
                                              {{kIsGrasping, o}, {kLiftUp, o}},
                                              {{kIsGrasping, o}, {kCarryBack, o}},
                                              {{kPutDown, o}},
                                              {{kLetGo, o}},
                                              {{kRetractHome, {}}}}});
}

}  // namespace osm::behaviors
