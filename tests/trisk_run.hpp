// The run options that start the Trisk behaviors (behaviors/trisk.hpp, thesis §4.1) in a scenario
// run, with the behaviors' models loaded once, for the tests that run scenarios with the robot —
// told what a lone "pick up" asks for as the scenario says (`pick_up:`), as `osm run` tells it.
#pragma once
#include <memory>
#include <string>

#include "behaviors/trisk.hpp"
#include "sim/scenario_run.hpp"

namespace osm::test {

inline sim::RunOptions trisk_run_options() {
  sim::RunOptions o;
  o.install = [](Engine& engine, Planning& planning, sim::ScenarioWorld& world,
                 const sim::Scenario& s) {
    static const auto models =
        behaviors::TriskModels::load(std::string(OSM_SOURCE_DIR) + "/behaviors");
    if (s.pick_up_shows) engine.set_parameter(behaviors::kPickUpShows, true);
    return std::shared_ptr<void>(
        behaviors::start_trisk(engine, world.robot(), models, &planning, s.motivations));
  };
  return o;
}

}  // namespace osm::test
