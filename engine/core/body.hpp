// thesis §4.4: the robot's body as the engine sees it — hardware interface modules behind one
// seam. At the start of every tick the engine asks the body for a fresh snapshot of its sensors
// (joint states, fingertip forces, camera frames, speech text); at the end it asks the body to
// send the commands its behaviors issued during the tick. A real robot driver implements this;
// the simulator is one implementation. The engine and the behaviors see nothing else.
#pragma once
#include "engine/base/time.hpp"

namespace osm {

class Body {
 public:
  virtual ~Body() = default;
  // Read every device into this tick's snapshot.
  virtual void sense(Tick now) = 0;
  // Send the commands issued during this tick.
  virtual void actuate(Tick now) = 0;
};

}  // namespace osm
