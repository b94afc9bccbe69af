// thesis Figure 4-6: the belief context drawn over the segmenter's view. From the engine's
// belief context only (what the robot believes, never the simulator's truth): the regions of the
// last segmentation, each object schema's tracked region with its category labels (one not seen
// now dashed where its believed location projects), the occlusion zone the arm's projection
// wrote, the hand's tool point, and recent fingertip contacts — over the camera frame, scaled up
// for reading.
#pragma once
#include <opencv2/core.hpp>

#include "engine/core/engine.hpp"
#include "hal/camera_geometry.hpp"
#include "hal/device_interfaces.hpp"

namespace osm::report {

// An object schema's label, its id and categories: "#9 red block large" ("(held)" when held).
std::string schema_label(const Schema& s);

// The frame (RGB) with the overlay, as a BGR image `scale` times its size (by default as many
// times as makes it at least 640 pixels wide: twice a 320 x 240 frame, a 640 x 480 one as it is).
cv::Mat belief_overlay(const Engine& engine, const hal::Frame& frame, const hal::Intrinsics& k,
                       int scale = 0);

}  // namespace osm::report
