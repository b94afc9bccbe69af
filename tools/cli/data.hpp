// Where `osm` finds its data — the behaviors' models (vision, language), the robot models, the
// ROS topics file: beside an installed osm (PREFIX/bin/osm reads PREFIX/share/osm, which
// `meson install` lays out as the source tree is), else the source tree it was built from.
// Scenarios, golden digests and the Token Test files are the source tree's.
#pragma once
#include <string>

namespace osm::cli {

const std::string& data_dir();  // a folder with behaviors/, sim/models/ and hal/ros/
std::string behaviors_dir();    // data_dir()/behaviors
std::string models_dir();       // data_dir()/sim/models
std::string model_path();       // the Trisk's URDF

}  // namespace osm::cli
