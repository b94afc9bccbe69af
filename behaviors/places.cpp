// thesis §3.3.3 (location schemas), §4.9 ("move the red block to the left of the green block"):
// places the person names.
//
//  - A place is a location schema labelled with its relation (`left_of`, `right_of`, `behind`,
//    `in_front_of`, `beside`, `on`) or direction (`left`, `right`, `forward`, `back`); its
//    coordination process keeps it while something is bound to it.
//  - Locate(place, landmark), a sensory process: once the landmark has a location, writes the
//    place's `location` — `place_distance` (15 cm) from the landmark in the named direction, from
//    the robot's point of view (x away from the robot, y to its left). For a bare direction the
//    landmark is the object itself, at the moment it is located: "to the left" of where it was.
//    `on` is the landmark's own location: LowerToRest then lowers the object until it rests on
//    the landmark's top.
//  - PutAt(obj, place): [IsGrasping(obj)] [IsGrasping(obj), LiftUp(obj), Weigh(obj)]
//    [IsGrasping(obj), CarryTo(obj, place)] [LowerToRest(obj)] [OpenHand]
//    → AtLocation(obj, place)
//  - Move(obj, place, landmark): [Locate(place, landmark)] [AtLocation(obj, place)] [RetractHome]
//    — the verb "move" / "put": what the person asks for.
#include <map>

#include "behaviors/belief_read.hpp"
#include "behaviors/trisk.hpp"

namespace osm::behaviors {
namespace {

// The unit direction of a relation or direction word, in the table plane.
std::optional<Eigen::Vector2d> direction_of(const std::string& label) {
  static const std::map<std::string, Eigen::Vector2d> kDirections = {
      {"left_of", {0, 1}},      {"left", {0, 1}},     {"right_of", {0, -1}},
      {"right", {0, -1}},       {"behind", {1, 0}},   {"back", {1, 0}},
      {"in_front_of", {-1, 0}}, {"forward", {-1, 0}}, {"beside", {0, 1}},
      {"on", {0, 0}}};
  const auto it = kDirections.find(label);
  if (it == kDirections.end()) return std::nullopt;
  return it->second;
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

Behavior Locate(ProcessRef self, Trisk* t) {
  const SchemaId place = self.binding(0);
  const std::optional<Eigen::Vector2d> dir = direction_of(self.belief().schema(place)->label);
  if (!dir) co_return Outcome::failure("no such place: " + self.belief().schema(place)->label);
  for (;;) {
    if (const auto at = location_of(self.belief(), self.binding(1))) {
      const double d = t->actions.place_distance;
      self.write(place, "location",
                 Vector{at->x() + d * dir->x(), at->y() + d * dir->y(), at->z()});
      co_return Outcome::success();
    }
    co_await next_tick();
  }
}

}  // namespace

void define_places(Trisk& trisk, const TriskStart& start) {
  if (start.planning == nullptr) return;  // places are planned to
  Planning& planning = *start.planning;
  define(trisk,
         {.name = "PlaceCoordination",
          .kind = ProcessKind::Coordination,
          .slots = {{"place", SchemaType::Location}}},
         PlaceCoordination);
  define(trisk,
         {.name = "Locate",
          .kind = ProcessKind::Sensory,
          .slots = {{"place", SchemaType::Location}, {"landmark", SchemaType::Object}}},
         Locate);
  const BindingSlot obj{"obj", SchemaType::Object}, place{"place", SchemaType::Location},
      landmark{"landmark", SchemaType::Object};
  const std::vector<std::string> o = {"obj"};
  planning.define(PlanFragmentClass{.name = "PutAt",
                                    .slots = {obj, place},
                                    .steps = {{{"IsGrasping", o}},
                                              {{"IsGrasping", o}, {"LiftUp", o}, {"Weigh", o}},
                                              {{"IsGrasping", o}, {"CarryTo", {"obj", "place"}}},
                                              {{"LowerToRest", o}},
                                              {{"OpenHand", {}}}},
                                    .effects = {{"AtLocation", {"obj", "place"}}}});
  planning.define(PlanFragmentClass{.name = "Move",
                                    .slots = {obj, place, landmark},
                                    .steps = {{{"Locate", {"place", "landmark"}}},
                                              {{"AtLocation", {"obj", "place"}}},
                                              {{"RetractHome", {}}}}});
}

}  // namespace osm::behaviors
