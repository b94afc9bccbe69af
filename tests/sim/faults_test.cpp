// The simulated devices' injected faults — a joint reads NaN or stays frozen while the
// fault lasts and reads true again after it; fingertip force spikes come only during their fault,
// the same for the same seed; and the hand's host process drops them.
#include <gtest/gtest.h>

#include <cmath>

#include "scripted.hpp"
#include "sim/trisk.hpp"

namespace osm {
namespace {

struct Faults : ::testing::Test {
  hal::RobotModel model = hal::RobotModel::load(test::model_path());

  static void step(sim::SimulatedTrisk& t, Tick& now) {
    t.sense(now);
    t.actuate(now);
    ++now;
  }
  // One tick, then a fault on `joint` from now for `seconds`.
  static void fault_after_a_tick(sim::SimulatedTrisk& t, Tick& now, sim::FaultKind kind,
                                 double seconds, const std::string& joint) {
    step(t, now);
    const double t0 = static_cast<double>(now * t.tick()) / 1e6;
    t.inject({kind, t0, t0 + seconds, joint});
  }
};

TEST_F(Faults, AFrozenJointReadsWhatItReadWhenTheFaultBeganThenTheTruthAgain) {
  sim::SimulatedTrisk trisk(model);
  Tick now = 0;
  fault_after_a_tick(trisk, now, sim::FaultKind::JointFrozen, 0.5, "shoulder_yaw");
  step(trisk, now);
  const double frozen = trisk.arm().positions()[0];
  trisk.arm().move_joints({frozen + 0.3, -0.6, 1.4, 0, 0.8, 0}, milliseconds(400));
  for (int i = 0; i < 45; ++i) step(trisk, now);
  EXPECT_DOUBLE_EQ(trisk.arm().positions()[0], frozen) << "the encoder says nothing moved";
  EXPECT_GT(std::abs(trisk.scene().angle("shoulder_yaw") - frozen), 0.1) << "but it did";
  for (int i = 0; i < 10; ++i) step(trisk, now);
  // (read before the tick's physics steps, so within a tick's motion)
  EXPECT_NEAR(trisk.arm().positions()[0], trisk.scene().angle("shoulder_yaw"), 0.02);
}

TEST_F(Faults, ANaNJointIsNeverSeenByTheArmAndTheNeckReadsOnUndisturbed) {
  sim::SimulatedTrisk trisk(model);
  Tick now = 0;
  fault_after_a_tick(trisk, now, sim::FaultKind::JointNaN, 0.3, "elbow");
  for (int i = 0; i < 20; ++i) {
    step(trisk, now);
    for (double q : trisk.arm().positions()) ASSERT_TRUE(std::isfinite(q));
    EXPECT_FALSE(trisk.arm().sensing());
    EXPECT_NEAR(trisk.neck().positions()[0], trisk.scene().angle("neck_pan"), 0.02);
  }
  for (int i = 0; i < 15; ++i) step(trisk, now);
  EXPECT_TRUE(trisk.arm().sensing());
  EXPECT_TRUE(trisk.senses_joint("elbow"));
  EXPECT_FALSE(trisk.senses_joint("knee"));
}

// The fingertip readings (the touch device) during a force-spike fault.
TEST_F(Faults, ForceSpikesComeOnlyDuringTheirFaultAndTheSameForASeed) {
  auto spikes = [&](std::uint64_t seed) {
    sim::TriskConfig c;
    c.scene.seed = seed;
    sim::SimulatedTrisk trisk(model, c);
    Tick now = 0;
    std::vector<int> ticks;  // at which some fingertip read more than 4 N
    trisk.inject({sim::FaultKind::ForceSpikes, 0.2, 0.7, {}});
    for (int i = 0; i < 100; ++i) {
      step(trisk, now);
      for (int f = 0; f < 3; ++f) {
        if (trisk.robot().touch.fingertip(f).force.norm() > 4) ticks.push_back(i);
      }
    }
    return ticks;
  };
  const std::vector<int> a = spikes(7);
  EXPECT_EQ(spikes(7), a);
  ASSERT_GE(a.size(), 20u) << "a quarter of 150 fingertip readings, roughly";
  EXPECT_GE(a.front(), 20);
  EXPECT_LT(a.back(), 71);
  EXPECT_NE(spikes(8), a);
}

}  // namespace
}  // namespace osm
