// The simulated camera's palette (thesis §4.4.4, §4.5.2): the colour each named colour is drawn
// in, and the labels a pixel of a labelled training image can carry. The scene's faces and the
// renderer take their colours and labels from here.
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace osm::sim {

// What each pixel shows, for labelled training images: "none" (a spurious blob), "floor",
// "table" (shadows included), "robot" (its links and the equipment), or an object's colour.
const std::vector<std::string>& pixel_labels();
// The index of `name` in pixel_labels() (its size if there is none so named).
std::uint8_t pixel_label(const std::string& name);

// The RGB value of a colour name (the scenario's and the segmenter's vocabulary).
Eigen::Vector3d color_rgb(const std::string& name);

}  // namespace osm::sim
