// The perception's settings in one place (thesis §4.7.2: the preset size threshold, the
// persistence period of provisional trackers, "several seconds" before a position is unknown,
// the occlusion zone's margin, the categorisers' hysteresis).
#pragma once
#include "engine/base/time.hpp"

namespace osm::behaviors {

// Settings in pixels are for an image 320 pixels wide, and scale with the camera's width
// (`pixel_scale`): an object covers four times the pixels at 640.
struct PerceptionConfig {
  int min_region_area = 40;             // pixels: smaller regions are not reported
  double table_margin = 0.03;           // m: a region located further beyond the table's edge
                                        // is not on it (fallen to the floor): not located
  SimTime persist = milliseconds(600);  // a provisional tracker's region must last this long
  SimTime lost_after = seconds(3);      // unseen (in view, not occluded): position unknown
  SimTime forget_after = seconds(2);    // unknown this much longer: the object has left
  double claim_within = 1.5;            // the largest claim distance a tracker accepts
  double claim_metres = 0.04;           // position difference worth 1 in the claim distance
  double occlusion_margin_px = 8;       // around the projected arm and hand
  int category_window = 10;             // observations the categorisers look back over
  double category_switch = 0.8;         // the share a new category needs to replace the old
  double large_width = 0.043;  // metres across its top: from here an object is "large" (§5.2)
  double square_top = 0.87;    // a top filling this much of its smallest rectangle is square
                               // (a square fills 1, a disc π/4)
  double sides_seen = 0.05;    // the share of a region in shade from which it has sides below a
                               // flat top (a ball, lit all over, has none)
  double top_hidden = 0.8;     // ... and from which, another object's foot on its upper edge,
                               // its top is hidden by that one standing on it (a block's region
                               // is about half in shade, a disc's a third)
  SimTime attend_person = seconds(2);  // facing the person after hearing or saying something
  double look_at_table_priority = 0.2;
  double look_at_person_priority = 0.5;
  double meanshift_trusted = 0.5;  // mean-shift confidence preferred over the segmenter's
  double pile_seen = 0.01;         // m: a support seen (on a pile) this far from the one believed
                                   // replaces it
};

// How many of the camera's pixels make one of the settings' pixels across.
inline double pixel_scale(int image_width) { return image_width / 320.0; }

}  // namespace osm::behaviors
