// A pose as an interaction-history value: the translation, then the rotation row by row.
#pragma once
#include "engine/base/value.hpp"
#include "hal/kinematics.hpp"

namespace osm::behaviors {

// Into `v`, reusing its storage (no allocation once it has held a pose).
inline void to_value(const hal::Pose& p, Vector& v) {
  v.assign({p.translation().x(), p.translation().y(), p.translation().z()});
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) v.push_back(p.linear()(r, c));
  }
}

inline hal::Pose pose_of(const Vector& v) {
  hal::Pose p = hal::Pose::Identity();
  p.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) p.linear()(r, c) = v[3 + 3 * r + c];
  }
  return p;
}

}  // namespace osm::behaviors
