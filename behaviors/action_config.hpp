// The thresholds and distances of the touch, collision and action processes in one place
// (thesis §4.7.1: "a set of hand-coded thresholds", the 10 cm withdrawal, the 15 cm lift, the
// half second a provisional touch tracker waits; §4.7.2: weight "categorized based on a
// programmed threshold").
#pragma once
#include <cmath>

#include "engine/base/time.hpp"

namespace osm::behaviors {

struct ActionConfig {
  // --- contact and collision (§4.7.1)
  double torque_collision = 35.0;  // N·m of residual at any arm joint (free motion: to ~27)
  SimTime stop_settle = milliseconds(300);  // after a move stopped short: braking, not collision
  double touch_contact = 0.3;               // N on a fingertip: a touch contact
  double touch_collision = 6.0;             // N: a collision (parameter "touch_collision", §3.4.7)
  double volume_margin = 0.0;               // m: the location-based check's clearance
  double withdraw = 0.10;  // m: the collision reaction moves the hand this far away
  // --- touch tracking (§4.7.1)
  double claim_contact = 0.08;   // m: a contact this near an object's location may be its own
  double table_surface = 0.005;  // m: contacts at or below this height are the table's
  SimTime grasp_persist = milliseconds(500);  // a provisional touch tracker's wait
  double disagree = 0.06;  // m: touch and vision this far apart are two objects (§4.8)
  // --- weight (§4.7.2)
  double heavy_newtons = 2.5;  // the load held in the hand above which an object is heavy
  // --- actions (§4.7.1 "Object-Directed Actions", §4.9)
  double grip_force = 4.0;                    // N per fingertip
  SimTime grasp_settled = milliseconds(300);  // a grasp held this long closes the hand
  double grasp_height = 0.03;                 // m: the tool above the table for a grasp from above
  SimTime look_again = milliseconds(1500);    // a grasp of what was only felt waits to see it
  double approach_height = 0.16;              // m: the tool above the table before descending
  double lift_height = 0.15;                  // m: PickUp holds the object at least this high
  double person_at[2] = {0.45, -0.35};        // m: where on the table the person is handed things
  double side_height = 0.05;     // m: the tool above the table for a grasp from the side
  double side_standoff = 0.12;   // m: where a side approach starts, short of the object
  double beside = 0.08;          // m: MoveObjectTo puts the object this far from the target
  double at_object = 0.03;       // m: AtObject's tolerance across the table, and about the grasp's
                                 // height for an object 5 cm high (the fingertips near its top);
                                 // that less 2 cm under the top of a lower one, down to
  double at_grasp_low = 0.01;    // m: this (a flat token, 2.5 cm high, is held near the table)
  double on_top = 0.01;          // m: a fingertip touching this near the object's top is on a top
  double at_location = 0.05;     // m: AtLocation's tolerance
  double resting_above = 0.06;   // m: an object's centre over its support, at most, at rest
  double tap_clearance = 0.005;  // m: the pointing hand's room from the neighbours at the touch
  double tap_overshoot = 0.015;  // m: the fingertip this far below the top and nothing: not there
  int tap_attempts = 3;          // times a tap looks again and comes down before it gives up
  double grasp_margin = 0.008;   // m: the opened fingertips at least this far beyond its side
  double grasp_clearance = 0.005;  // m: ... and, opened wider, this far from the neighbours
  double place_distance = 0.15;    // m: a named place ("left of the block") from its landmark
  double beside_distance = 0.115;  // m: "next to", "beside": nearer (people allow 12-13 cm)
  double place_clearance = 0.075;  // m: a place this near another object's centre is taken
  SimTime move_time = milliseconds(1500);  // a reach
  double slow_moves = 2.0;                 // "slowly": every move takes this many times as long
  double quick_moves = 0.6;                // "quickly"; the joints' velocity limits still hold
  SimTime short_move = milliseconds(700);  // a descent, a lift, a withdrawal
  SimTime reading_wait = seconds(2);       // a motion waits this long for a joint reading back
  double straight_step = 0.05;             // m: the steps of a straight lift or put-down
  double clear_margin = 0.03;  // m: the hand (and what it carries) this far over what is under it
  double clear_reach = 0.06;   // m: an object whose side is this near the hand's way is under it
  double felt_load = 0.3;      // N: PutDown feels an object come to rest when it carries this much
  double rest_load = 0.4;      // ... and the load falls under this share of what it carried
  double min_support = 0.02;   // m: an object resting lower than this stands on the table
  // --- pushing an object along the table (manipulation.cpp)
  double push_distance = 0.05;    // m: how far, when the engine parameter push_distance is unset
  double push_finger = 0.0;       // rad: finger 3 held straight beside the axis, a 1.2 cm paddle
                                  // that goes down into a 2 cm gap behind a token
  double push_height = 0.015;     // m: the paddle's lowest point over the object's support (below
                                  // a token's middle: it slides, not tips; fingers 1 and 2, 7 cm
                                  // higher, pass over a 5 cm cube)
  double push_standoff = 0.005;   // m: the paddle this far behind the object before it pushes
  double push_aside = 0.015;      // m: ... behind its middle, or up to this far to either side
  double push_clearance = 0.003;  // m: the hand's room from the neighbours there, at least
  double push_force = 3.0;        // N: a paddle pressing harder pushes something stuck: it stops
  double push_back = 0.01;        // m: the paddle backs off this far before it lifts away
  double push_tolerance = 0.015;  // m: seen this near the place, it is there
  int push_attempts = 3;          // pushes from where it is seen before "I can't push it that far"
  // --- turning an object about the vertical (manipulation.cpp)
  double turn_angle = M_PI / 4;  // rad, counterclockwise: when the parameter turn_angle is unset
  double turn_raise = 0.015;     // m: raised this much off its support to turn
  double turn_step = M_PI / 12;  // rad: the wrist turns in steps of at most this
  double turn_tolerance = 0.17;  // rad (10°): seen this near the yaw asked for (modulo 90°)
  // --- requests (§3.5.1)
  SimTime resolve_for = seconds(5);  // a noun phrase that matches nothing this long fails
  SimTime rank_after = seconds(1);   // "the leftmost …", "… behind …": judged after this look
  double give_up_priority = 0.2;     // the arm goes home after a request failed, at this priority
};

}  // namespace osm::behaviors
