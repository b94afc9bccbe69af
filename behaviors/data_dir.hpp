// Where an installed OSM's data is — the behaviors' models (vision/*.train, language/), the
// robot's URDF (sim/models/), the ROS topics (hal/ros/): $OSM_DATA_DIR when it is set, else the
// share/osm beside the installed library that holds this function (libosm_data.so, found with
// dladdr: PREFIX/lib/<triplet>/ → PREFIX/share/osm), so an install moved to another folder is
// found with no variable; else the folder `meson install` was configured with. None holds the
// data: a RuntimeError naming every folder tried. A controller that embeds the engine needs no
// macro of its own (docs/embedding.md).
#pragma once
#include <string>

namespace osm::behaviors {

std::string data_dir();

}  // namespace osm::behaviors
