// A scenario's world — see scenario_world.hpp.
#include "sim/scenario_world.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace osm::sim {

const GroundTruth::Object* GroundTruth::object(const std::string& id) const {
  const auto it =
      std::find_if(objects.begin(), objects.end(), [&](const Object& o) { return o.id == id; });
  return it == objects.end() ? nullptr : &*it;
}

namespace {

constexpr double kDepth = 0.002;  // m: more than touching, as neighbours placed edge to edge do

// Why an object placed in the scene (all of them: `id` empty) cannot be: off the table top, or
// overlapping another where the physics would throw them apart; empty if it can.
std::string misplaced(const Scene& scene, const std::string& id = "") {
  for (const Scene::ObjectState& o : scene.objects()) {
    if (!id.empty() && o.spec.id != id) continue;
    const Eigen::Vector2d at = o.pose.translation().head<2>();
    if (const std::string top = off_table(at); !top.empty()) {
      char where[64];
      std::snprintf(where, sizeof where, "(%.3f, %.3f)", at.x(), at.y());
      return "'" + o.spec.id + "' would be at " + where + ", off the table (" + top + ")";
    }
  }
  if (const std::optional<Scene::Overlap> o = scene.overlap(kDepth, id)) {
    char depth[32];
    std::snprintf(depth, sizeof depth, "%.0f", o->depth * 1000);
    return "objects '" + o->a + "' and '" + o->b + "' overlap by " + depth +
           " mm where they are placed (the physics would throw them apart)";
  }
  return {};
}

}  // namespace

void place_objects(const Scenario& scenario, std::uint32_t seed, Scene& scene) {
  for (const ObjectSpec& o : scene_objects(scenario, seed)) scene.add_object(o);
  if (const std::string why = misplaced(scene); !why.empty()) {
    throw ScenarioError(scenario.file + ": field '" + (scenario.board ? "board" : "scene") +
                        "': " + why);
  }
}

TriskConfig trisk_config(const Scenario& scenario, std::uint32_t seed) {
  TriskConfig config;
  config.scene.seed = seed;
  config.camera = scenario.camera;
  config.camera_period_ticks =
      std::max(1, static_cast<int>(std::lround(1e6 / static_cast<double>(config.tick) /
                                               scenario.camera_rate_hz)));
  return config;
}

void apply(const Event& e, const std::string& file, const std::string& heard,
           TriskHardware& hardware, double now_s) {
  Scene& scene = hardware.scene();
  // What an event puts somewhere goes through the initial scene's checks, where it lands then.
  const auto placed = [&](const std::string& id) {
    if (const std::string why = misplaced(scene, id); !why.empty()) {
      char at[32];
      std::snprintf(at, sizeof at, "%.2f s", now_s);
      throw ScenarioError(file + ":" + std::to_string(e.line) + ": field 'events': at " + at +
                          ", " + why);
    }
  };
  switch (e.kind) {
    case Event::Kind::Say: hardware.speech().hear(e.text); break;
    case Event::Kind::SayAudio: hardware.speech().hear(heard); break;
    case Event::Kind::AddObject: {
      if (e.object.on.empty()) {
        scene.add_object(e.object);
      } else {  // on what it rests on, where that stands now
        const Scene::ObjectState base = *scene.object(e.object.on);
        scene.add_object(resting_on(e.object, base.spec, base.pose.translation().head<2>(),
                                    lowest_point(base.spec, base.pose)));
      }
      placed(e.object.id);
      break;
    }
    case Event::Kind::RemoveObject: scene.remove_object(e.id); break;
    case Event::Kind::MoveObject: {
      const auto o = scene.object(e.id);
      scene.set_object_pose(e.id, Eigen::Vector3d(e.to.x(), e.to.y(), o->pose.translation().z()),
                            0);
      placed(e.id);
      break;
    }
    case Event::Kind::Swap: {
      const auto a = scene.object(e.id), b = scene.object(e.other);
      scene.set_object_pose(e.id, b->pose.translation() + Eigen::Vector3d(0, 0, 0.002), 0);
      scene.set_object_pose(e.other, a->pose.translation() + Eigen::Vector3d(0, 0, 0.002), 0);
      placed(e.id);
      placed(e.other);
      break;
    }
    case Event::Kind::Push: scene.set_object_velocity(e.id, e.velocity); break;
    case Event::Kind::Fault:
      hardware.inject({e.fault, now_s, now_s + e.duration_s, e.joint});
      break;
  }
}

void observe(const TriskHardware& hardware, GroundTruth& truth) {
  const Scene& scene = hardware.scene();
  const std::vector<Scene::ObjectState> objects = scene.objects();
  truth.objects.resize(objects.size());
  for (std::size_t i = 0; i < objects.size(); ++i) {
    truth.objects[i].id = objects[i].spec.id;
    truth.objects[i].at = objects[i].pose.translation();
    const Eigen::Matrix3d& r = objects[i].pose.linear();
    truth.objects[i].yaw = std::atan2(r(1, 0), r(0, 0));
    truth.objects[i].bottom = lowest_point(objects[i].spec, objects[i].pose);
  }
  truth.hand_contacts = scene.hand_contacts();
  truth.tool = scene.link_pose("tool").translation();
  const std::vector<std::string>& spoken = hardware.speech().spoken();
  truth.spoken.insert(truth.spoken.end(),
                      spoken.begin() + static_cast<std::ptrdiff_t>(truth.spoken.size()),
                      spoken.end());
  truth.physics = scene.state_hash();
}

SimulatedWorld::SimulatedWorld(const Scenario& scenario, const hal::RobotModel& model,
                               std::uint32_t seed)
    : scenario_(scenario), trisk_(model, trisk_config(scenario, seed)) {
  place_objects(scenario, seed, trisk_.scene());
  observe(trisk_.hardware(), truth_);
}

void SimulatedWorld::fire(std::size_t index, const std::string& heard, double now_s) {
  apply(scenario_.events.at(index), scenario_.file, heard, trisk_.hardware(), now_s);
}

void SimulatedWorld::actuate(Tick now) {
  trisk_.actuate(now);
  observe(trisk_.hardware(), truth_);
}

}  // namespace osm::sim
