// "Time-critical paths allocate nothing per tick in steady state": the arm's dynamics that the
// torque-collision process evaluates every tick (thesis §4.7.1) count no operator new.
#include <gtest/gtest.h>

#include <cstdlib>
#include <new>

#include "hal/kinematics.hpp"

namespace {
std::size_t g_allocations = 0;
}

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace osm::hal {
namespace {

TEST(NoAlloc, JointTorquesAllocateNothing) {
  const Chain arm = RobotModel::load(std::string(OSM_SOURCE_DIR) + "/sim/models/trisk.urdf")
                        .chain("torso", "tool");
  const std::vector<double> q = {0.3, -0.4, 1.1, 0.2, 0.7, -0.5};
  const std::vector<double> qdd = {0.1, 0.2, -0.3, 0.0, 0.5, 1.0};
  const std::size_t before = g_allocations;
  double sum = 0;
  for (int i = 0; i < 100; ++i) sum += arm.joint_torques(q, qdd).sum();
  EXPECT_EQ(g_allocations - before, 0u);
  EXPECT_NE(sum, 0.0);
  // And the counter does count: the frames come back in a vector.
  EXPECT_FALSE(arm.frames(q).empty());
  EXPECT_GT(g_allocations - before, 0u);
}

}  // namespace
}  // namespace osm::hal
