// docs/architecture.md "Design rules", errors: the two kinds of exception OSM throws, and every
// error class derives from one of them.
//   LogicError    a programming error — the code using the engine, the HAL or the simulator
//                 broke a rule of its interface (an unknown behavior class, a wrong number of
//                 bindings, a write to a history the process may not write). A bug to fix; a
//                 behavior that throws one fails only its own process.
//   RuntimeError  a condition of the run — input that is wrong (a scenario, a lexicon, a robot
//                 model, a recording), a file that cannot be written, a device or a graph that
//                 does not answer. The message names what and where, for the user to fix.
// Failures of behaviors are neither: they are values (engine/core/failure.hpp).
#pragma once
#include <stdexcept>

namespace osm {

class LogicError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

class RuntimeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace osm
