// What `osm run` and `osm bench scenario` share — see scenario_setup.hpp.
#include "tools/cli/scenario_setup.hpp"

#include <filesystem>
#include <memory>

#include "behaviors/trisk.hpp"
#ifdef OSM_SPEECH
#include "hal/speech/recognizer.hpp"
#endif
#include "tools/cli/data.hpp"

namespace osm::cli {

hal::RobotModel scenario_model(const sim::Scenario& scenario) {
  const std::string models = models_dir();
  const std::string path = models + "/" + scenario.robot + ".urdf";
  if (scenario.robot.find('/') != std::string::npos || !std::filesystem::exists(path)) {
    throw sim::ScenarioError(scenario.file + ":" + std::to_string(scenario.robot_line) +
                             ": field 'robot': no robot model '" + scenario.robot + "' in " +
                             models);
  }
  return hal::RobotModel::load(path);
}

sim::InstallBehaviors trisk_behaviors() {
  // The models loaded once, at the first run, and shared by every run after it.
  auto models = std::make_shared<std::shared_ptr<const behaviors::TriskModels>>();
  return [models](Engine& engine, Planning& planning, sim::ScenarioWorld& world,
                  const sim::Scenario& s) {
    if (!*models) *models = behaviors::TriskModels::load(behaviors_dir());
    if (s.pick_up_shows) engine.set_parameter(behaviors::kPickUpShows, true);
    return std::shared_ptr<void>(
        behaviors::start_trisk(engine, world.robot(), *models, &planning, s.motivations));
  };
}

std::function<std::string(const std::string& wav)> trisk_listener() {
#ifdef OSM_SPEECH
  auto ears = std::make_shared<std::unique_ptr<hal::speech::Recognizer>>();
  return [ears](const std::string& wav) {
    if (!*ears) *ears = hal::speech::trisk_recognizer(behaviors_dir() + "/language");
    return (*ears)->decode_file(wav);
  };
#else
  return {};
#endif
}

}  // namespace osm::cli
