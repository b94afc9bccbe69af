// What `osm run` and `osm bench scenario` share: the robot model a scenario names, and the Trisk
// behaviors installed on the scenario runner's engine with the scenario's motivations.
#pragma once
#include <functional>
#include <string>

#include "hal/kinematics.hpp"
#include "sim/scenario.hpp"
#include "sim/scenario_run.hpp"

namespace osm::cli {

// The model `robot:` names, from the models folder; a sim::ScenarioError naming the file, line
// and field if there is none.
hal::RobotModel scenario_model(const sim::Scenario& scenario);

// start_trisk() with the training and language files of the source tree and the scenario's
// motivations, told what a lone "pick up" asks for (the scenario's `pick_up:`).
sim::InstallBehaviors trisk_behaviors();

// The speech recognizer for say_audio events (hal/speech, Trisk's grammar and lexicon), made at
// the first event; nothing when this build has no speech.
std::function<std::string(const std::string& wav)> trisk_listener();

}  // namespace osm::cli
