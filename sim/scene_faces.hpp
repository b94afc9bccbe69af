// The scene as the simulated camera sees it (thesis §4.1, the simulated Trisk): every visible
// face — the floor, the table and equipment, the objects' shadows on the table, the objects and
// the robot's links — as a polygon in the image with its depth, shaded colour, layer and pixel
// label, in the order to draw them (layer by layer, each far to near). The renderer draws them.
#pragma once
#include <opencv2/core.hpp>

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "hal/camera_geometry.hpp"
#include "sim/scene.hpp"

namespace osm::sim {

// Layers are drawn in order — the floor, the table top, shadows on it, then everything else —
// and each layer far to near.
enum Layer { kFloorLayer, kTableLayer, kShadowLayer, kThingLayer };

struct Face {
  std::vector<cv::Point> points;
  double depth = 0;       // mean distance along the optical axis
  Eigen::Vector3d color;  // shaded, 0..255
  Layer layer = kThingLayer;
  std::uint8_t label = 0;  // index into pixel_labels() (palette.hpp)
};

inline const Eigen::Vector3d kFloorColor(70, 70, 75);  // also what is seen where nothing is

// The faces of `scene` seen from `camera` (the camera link's pose) through `k`, sorted to draw;
// with `shadows`, each object's shadow on the table.
std::vector<Face> scene_faces(const Scene& scene, const Eigen::Isometry3d& camera,
                              const hal::Intrinsics& k, bool shadows);

}  // namespace osm::sim
