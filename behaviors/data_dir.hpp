// Where an installed OSM's data is — the behaviors' models (vision/*.train, language/), the
// robot's URDF (sim/models/), the ROS topics (hal/ros/): $OSM_DATA_DIR when it is set (a staged
// or moved install: `OSM_DATA_DIR=$(pkg-config --variable=pkgdatadir osm)`), else the folder
// `meson install` put it in (PREFIX/share/osm, as this library was configured). A controller
// that embeds the engine needs no macro of its own (docs/embedding.md).
#pragma once
#include <string>

namespace osm::behaviors {

std::string data_dir();

}  // namespace osm::behaviors
