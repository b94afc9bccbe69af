// The simulated Trisk — see trisk.hpp.
#include "sim/trisk.hpp"

namespace osm::sim {

SimulatedTrisk::SimulatedTrisk(const hal::RobotModel& model, TriskConfig config)
    : tick_(config.tick),
      hardware_(model, config),
      body_(model, hardware_.devices(), config.tick) {}

void SimulatedTrisk::sense(Tick now) {
  hardware_.sense(now);
  body_.sense(now);
}

void SimulatedTrisk::actuate(Tick now) {
  body_.actuate(now);
  hardware_.step();
}

}  // namespace osm::sim
