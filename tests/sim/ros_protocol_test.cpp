// The scenario harness's messages between the runner and the simulator node
// (sim/ros/protocol.hpp) carry the ground truth to the last bit, and say what is wrong.
#include <gtest/gtest.h>

#include <cmath>

#include "hal/ros/topics.hpp"
#include "sim/ros/protocol.hpp"

namespace {

using namespace osm::sim;
using namespace osm::sim::ros;

TEST(RosProtocol, TheWorldArrivesToTheLastBitWithOnlyWhatWasNewlySaid) {
  GroundTruth sent;
  sent.objects = {{"red block", {0.1 + 0.2, -1.0 / 3.0, 5e-300}, -M_PI / 3, 1e-4},
                  {"b", {1e10, M_PI, -0.0}, 0.0, -0.0}};
  sent.hand_contacts = {"b"};
  sent.tool = {std::nextafter(0.5, 1.0), 2.0 / 7.0, -3.25};
  sent.spoken = {"okay", "the red block\nis light"};
  sent.physics = 0xfedcba9876543210ULL;
  GroundTruth got;
  got.spoken = {"okay"};  // what came before
  read_world(world_message(7, sent, 1), 7, got);
  ASSERT_EQ(got.objects.size(), 2u);
  EXPECT_EQ(got.objects[0].id, "red block");
  EXPECT_EQ(got.objects[0].at, sent.objects[0].at);
  EXPECT_EQ(got.objects[1].at, sent.objects[1].at);
  EXPECT_EQ(got.objects[0].yaw, sent.objects[0].yaw);
  EXPECT_EQ(got.objects[0].bottom, sent.objects[0].bottom);
  EXPECT_EQ(got.tool, sent.tool);
  EXPECT_EQ(got.hand_contacts, sent.hand_contacts);
  EXPECT_EQ(got.physics, sent.physics);
  EXPECT_EQ(got.spoken, (std::vector<std::string>{"okay", "the red block is light"}));
}

TEST(RosProtocol, ATickCarriesItsEventsAndTheWordsHeard) {
  const Control c = read_control(tick_message(42, {{3, ""}, {5, "touch the green block"}}));
  EXPECT_EQ(c.kind, Control::Kind::Tick);
  EXPECT_EQ(c.tick, 42);
  ASSERT_EQ(c.fired.size(), 2u);
  EXPECT_EQ(c.fired[0].event, 3u);
  EXPECT_EQ(c.fired[0].heard, "");
  EXPECT_EQ(c.fired[1].heard, "touch the green block");
  const Control b = read_control(begin_message("/a folder/s.yaml", 9));
  EXPECT_EQ(b.kind, Control::Kind::Begin);
  EXPECT_EQ(b.file, "/a folder/s.yaml");
  EXPECT_EQ(b.seed, 9u);
  EXPECT_EQ(read_control(end_message()).kind, Control::Kind::End);
}

TEST(RosProtocol, TheNodesErrorAnotherTickAndGarbageAreErrors) {
  GroundTruth t;
  EXPECT_THROW(read_world(error_message("no file x.yaml"), 0, t), osm::hal::ros::RosError);
  EXPECT_THROW(read_world(world_message(3, t, 0), 4, t), osm::hal::ros::RosError);
  EXPECT_THROW(read_control("hello"), osm::hal::ros::RosError);
  EXPECT_THROW(read_control("tick 1\nsomething 2"), osm::hal::ros::RosError);
  try {
    read_world(error_message("x.yaml:3: field 'seed': not a number"), 0, t);
  } catch (const osm::hal::ros::RosError& e) {
    EXPECT_STREQ(e.what(), "the simulator node: x.yaml:3: field 'seed': not a number");
  }
}

}  // namespace
