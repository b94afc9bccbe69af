// thesis §4.7.1 "Object-Directed Actions": bringing the hand to one object among others — on a
// Token Test board the neighbours stand 2 cm away. From the robot's model (the URDF the HAL and
// the simulator share): where the pointing fingertip is, and how far to open the fingers for an
// object's width; from the belief context: the neighbours, as volumes; and, of the poses an
// action could take, the one that leaves the hand the most room from them (FCL on the hand's own
// volumes, posed by the inverse kinematics), as the arm's volumes are already checked against the
// table.
#pragma once
#include <array>
#include <optional>
#include <span>
#include <vector>

#include "behaviors/trisk.hpp"
#include "hal/collision_volumes.hpp"

namespace osm::behaviors {

// The finger that points (hal::Hand::point).
inline constexpr int kPointingFinger = 2;

// Where the pointing fingertip is in the tool frame: the centre of the finger's end across the
// approach axis, and how far past the tool its lowest corner reaches along it.
struct Fingertip {
  Eigen::Vector2d across = Eigen::Vector2d::Zero();
  double beyond = 0;
  double ahead = 0;  // how far its end reaches along the tool's x axis past `across`
  double wide = 0;   // how wide its end is along the tool's y axis
};
Fingertip pointing_fingertip(const Trisk& t);
// The same with finger 3 at `angle` (hal::Hand::point(angle)).
Fingertip fingertip_at(const Trisk& t, double angle);

// The finger angle at which the fingertips' inner corners stand `margin` beyond half of `width`
// from the approach axis (within the hand's open and closed angles).
double opening_for(const Trisk& t, double width, double margin);

// The object schemas the robot believes stand within 20 cm of `at` (all but `obj`), as volumes:
// a block as a box of its width, height and yaw, anything else as an upright cylinder.
std::vector<hal::Obstacle> neighbours(const BeliefContext& b, SchemaId obj,
                                      const Eigen::Vector3d& at);

// Of the tool poses, the one whose hand (the arm at the inverse kinematics' solution, the hand's
// joints at `hand`: fingers 1-3 and the spread) has the most room from the obstacles; ties keep
// the earlier pose. Nothing if the arm reaches none of them. `volumes` are the calling process's
// own (hal::CollisionVolumes(robot.model)), posed here.
struct Aim {
  hal::Pose tool;
  double clearance = 0;  // m; negative: the hand would overlap an obstacle
};
std::optional<Aim> roomiest(const Trisk& t, hal::CollisionVolumes& volumes,
                            std::span<const hal::Obstacle> obstacles,
                            std::span<const hal::Pose> candidates,
                            const std::array<double, 4>& hand);

}  // namespace osm::behaviors
