// thesis §4.5.2, §4.7.2: the segmentation module as the behavior processes share it. Each new
// frame is segmented; every region gets its table location (from the camera's pose at the frame)
// (none when it falls beyond the table top: fallen off) and whether it lies in the occlusion zone;
// then the tracks — what each visual tracker follows — claim regions by a distance over colour,
// size and position, closest pairs first (a track whose object stands on another locates sightings
// on that one's top); a track last seen where the arm now hides it may claim a region further
// away, but only one no track claims at the plain distance (its own object may be the one that
// is still hidden, and a pushed neighbour of its colour is not it). A region the image's edge cuts (the camera turning, an object at the edge of
// the view) is not the whole silhouette: a track that has seen its object whole does not take it,
// and it starts no tracker. Regions left unclaimed outside the occlusion zone and the edge are
// offered for new trackers.
#pragma once
#include <Eigen/Geometry>
#include <map>
#include <optional>
#include <vector>

#include "behaviors/perception_config.hpp"
#include "behaviors/vision/segmenter.hpp"
#include "engine/base/ids.hpp"
#include "hal/robot.hpp"

namespace osm::vision {

struct Sighting {
  Region region;
  Eigen::Vector3d table = Eigen::Vector3d::Zero();  // where it is on the table
  bool located = false;                             // the ray met the table's top
  bool occluded = false;                            // in the occlusion zone
  bool cut = false;                                 // cut by the image's edge
};

struct Track {
  Sighting last;         // the last region claimed (its table point on the track's support)
  double support = 0;    // the height its object stands on (the table, or what it was put on)
  Tick seen = -1;        // the frame tick it was claimed at
  Tick born = -1;        // the frame tick it was first seen
  bool claimed = false;  // in the newest frame
  bool whole = false;    // claimed a sighting the image's edge did not cut
};

// The occlusion zone: convex polygons in the image (the projected arm and hand) and a margin.
struct OcclusionZone {
  std::vector<std::vector<Eigen::Vector2d>> polygons;
  double margin = 0;
  // Whether the zone covers p, or comes within `reach` of it (a region's half extent: the zone
  // covers part of that object).
  bool contains(const Eigen::Vector2d& p, double reach = 0) const;
};

// The convex hull of points, counter-clockwise in image coordinates (monotone chain).
std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> points);
// The zone as the arm's projection writes it: [polygons, n1, u, v, …, n2, …].
OcclusionZone zone_from(const std::vector<double>& written, double margin);

class Vision {
 public:
  Vision(hal::Robot robot, const ColorModel& colors, const behaviors::PerceptionConfig& config);

  // Segments the frame newer than the last one, if there is one, and matches it against the
  // tracks. Returns whether there was a new frame.
  bool update(const OcclusionZone& zone);
  // Whether the camera has a frame newer than the last one segmented.
  bool has_new_frame() const { return robot_.camera.frame(frame_tick_) != nullptr; }
  Tick frame_tick() const { return frame_tick_; }
  const std::vector<Sighting>& sightings() const { return sightings_; }
  // Sightings of the newest frame no track claimed, outside the occlusion zone.
  const std::vector<int>& unclaimed() const { return unclaimed_; }
  const OcclusionZone& zone() const { return zone_; }
  // Where a point on the table is in the image from the camera's current pose; none if outside
  // the frame or behind the camera.
  std::optional<Eigen::Vector2d> image_point(const Eigen::Vector3d& table_point) const;

  void add_track(ProcessId tracker, int sighting);
  void remove_track(ProcessId tracker) { tracks_.erase(tracker); }
  const Track* track(ProcessId tracker) const;
  // The object moved out of sight (in the hand): claim its region near `table` from now on.
  void expect_at(ProcessId tracker, const Eigen::Vector3d& table);
  // Its object stands `height` above the table (put on another object, or seen on a pile):
  // sightings are located on that plane for it, and its newest region is expected there.
  void set_support(ProcessId tracker, double height);

  const Segmenter& segmenter() const { return segmenter_; }

 private:
  // `hidden_far`: the position counted a quarter, for a track last seen behind the arm.
  double claim_distance(const Track& t, const Sighting& s, bool hidden_far) const;
  // Where `s` is for an object standing `support` above the table.
  Eigen::Vector3d located_on(const Sighting& s, double support) const;
  void match();

  hal::Robot robot_;
  const behaviors::PerceptionConfig& config_;
  Segmenter segmenter_;
  Tick frame_tick_ = -1;
  Eigen::Isometry3d camera_ = Eigen::Isometry3d::Identity();
  OcclusionZone zone_;
  std::vector<Sighting> sightings_;
  std::vector<int> unclaimed_;
  std::map<ProcessId, Track> tracks_;  // ordered: ties go to the older tracker
  std::vector<std::tuple<bool, double, ProcessId, int>> candidates_;  // hidden_far, distance, …
  std::vector<bool> taken_;
};

}  // namespace osm::vision
