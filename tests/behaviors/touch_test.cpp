// behaviors: touch (thesis §4.7.1) — the fingertips' contacts are written as contact points, a
// grasp of nothing the robot was reaching for is detected and, once it has lasted half a
// second, becomes a new object schema that the hand's position locates and that is `held`; the
// grasp's end is seen too; something pressed into the idle hand is grasped (curiosity). The arm
// and hand are driven through the HAL, as a person or a controller outside the planner would.
#include <gtest/gtest.h>

#include <cmath>

#include "behaviors/belief_read.hpp"
#include "behaviors/class_names.hpp"
#include "trisk_world.hpp"

namespace osm::behaviors {
namespace {

struct Touch : TriskWorld {
  void SetUp() override {
    body.scene().add_object({.id = "block",
                             .shape = sim::Shape::Box,
                             .size = {0.05, 0.05, 0.05},
                             .color = "green",
                             .mass = 0.1,
                             .at = {0.45, 0.0}});
    start();
  }
  const InteractionHistory& own(ProcessId p) const { return *engine.belief().unbound_history(p); }
  std::size_t count_bound(SchemaId s, std::string_view cls) const {
    std::size_t n = 0;
    for (ProcessId pid : engine.belief().schema(s)->processes)
      n += engine.process(pid)->cls->name == cls;
    return n;
  }
  // Down onto the block from above and close the hand on it.
  void grasp_block() {
    lower_open_hand(0.45, 0.0);
    body.robot().hand.close(4.0);
  }
};

TEST_F(Touch, AGraspOfNothingKnownBecomesAHeldSchemaAfterHalfASecond) {
  run(0.5);
  grasp_block();
  Tick grasped = -1;
  for (int i = 0; i < 300 && grasped < 0; ++i) {
    engine.tick();
    if (trisk->grasp().holding) grasped = trisk->grasp().since;
  }
  ASSERT_GE(grasped, 0) << "the grasp detector saw the grasp";
  EXPECT_EQ(trisk->grasp().target, kNoSchema) << "no Grasp fragment was running";
  const auto contacts = own(trisk->ids().contact_sources.front()).since(behaviors::kContact, 0);
  ASSERT_GE(contacts.size(), 2u) << "fingertip contacts were written";
  for (const HistoryEntry* e : contacts)
    EXPECT_GT(point_of(value_in(e, behaviors::kContact))->z(), 0.0);

  run(0.3);
  EXPECT_EQ(trisk->grasp().target, kNoSchema) << "not yet half a second";
  run(0.5);
  const SchemaId made = trisk->grasp().target;
  ASSERT_NE(made, kNoSchema) << "the provisional touch tracker requested a schema";
  EXPECT_EQ(count_bound(made, behaviors::kProvisionalTouchTracker), 1u) << "and bound itself to it";
  const Schema& s = *engine.belief().schema(made);
  EXPECT_GE(s.created_at - grasped, 50);
  run(0.1);
  EXPECT_TRUE(s.history.is_true(behaviors::kHeld));
  const auto at = location_of(engine.belief(), made);
  ASSERT_TRUE(at.has_value());
  const Eigen::Vector3d block = body.scene().object("block")->pose.translation();
  EXPECT_LT((at->head<2>() - block.head<2>()).norm(), 0.03) << "located by the hand";

  until_done(body.robot().hand.open());
  run(0.2);
  EXPECT_FALSE(trisk->grasp().holding);
  const bool* grasping = own(trisk->ids().grasp_detector).value(behaviors::kGrasping);
  const bool* held = s.history.value(behaviors::kHeld);
  ASSERT_TRUE(grasping && held) << "the hand and the block say so";
  EXPECT_FALSE(*grasping);
  EXPECT_FALSE(*held);
}

// The grasp has one writer, the grasp detector: any other process that asks to write it fails,
// with the reason, and the grasp is unchanged.
Behavior Meddler(ProcessRef self, Trisk* t) {
  t->grasp_to_write(self).holding = true;
  co_return Outcome::success();
}

TEST_F(Touch, OnlyTheGraspDetectorWritesTheGrasp) {
  define(*trisk, {.name = "Meddler", .kind = ProcessKind::Sensory}, Meddler);
  engine.trace().keep_text(true);
  const ProcessId meddler = engine.instantiate("Meddler");
  run(0.1);
  const std::string& trace = engine.trace().text();
  const std::size_t at = trace.find(",\"pid\":" + std::to_string(meddler) + ",\"ok\":false");
  ASSERT_NE(at, std::string::npos) << "the meddler failed";
  const std::string record = trace.substr(at, trace.find('\n', at) - at);
  EXPECT_NE(record.find("only the grasp detector writes the grasp, not Meddler"), std::string::npos)
      << record;
  EXPECT_FALSE(trisk->grasp().holding);
}

TEST_F(Touch, AHandClosingOnNothingIsNoGrasp) {
  run(0.5);
  until_done(body.robot().arm.move_to(hal::from_above({0.45, 0.25, 0.10}, 0.0), seconds(2)));
  body.robot().hand.close(4.0);
  run(2.0);
  EXPECT_FALSE(trisk->grasp().holding);
  const InteractionHistory* h = engine.belief().unbound_history(trisk->ids().grasp_detector);
  EXPECT_TRUE(h == nullptr || h->latest("grasping") == nullptr);
}

// §4.7.1: "a touch-based contact point detected on the inside surface of a fingertip leads to
// ... a grasping motion with low priority score, supported by the curiosity motivation" — a
// person handing the idle robot an object. Here the object is put down against the inside of
// finger 3 of the open hand (held at the table by a controller), and nothing else is going on.
struct TouchOffer : TriskWorld {
  void SetUp() override { start({"collision", "curiosity"}); }
};

TEST_F(TouchOffer, SomethingPressedIntoTheIdleHandIsGraspedAndBecomesASchema) {
  lower_open_hand(0.45, 0.0);
  for (int i = 0; i < 50; ++i) engine.tick();
  EXPECT_TRUE(planning->roots().empty()) << "idle";
  EXPECT_FALSE(trisk->grasp().holding);
  body.scene().add_object({.id = "gift",
                           .shape = sim::Shape::Box,
                           .size = {0.05, 0.05, 0.05},
                           .color = "green",
                           .mass = 0.1,
                           .at = {0.462, 0.0}});  // against finger 3, on the far side
  SchemaId made = kNoSchema;
  for (int i = 0; i < 300 && made == kNoSchema; ++i) {
    engine.tick();
    made = trisk->grasp().target;
  }
  const InteractionHistory* touch =
      engine.belief().unbound_history(trisk->ids().contact_sources.front());
  ASSERT_NE(touch, nullptr);
  EXPECT_NE(touch->latest("inside_contact"), nullptr);
  ASSERT_NE(made, kNoSchema) << "the hand closed on it and the grasp became a schema";
  EXPECT_TRUE(body.robot().hand.gripping());
  for (int i = 0; i < 10; ++i) engine.tick();
  EXPECT_TRUE(engine.belief().schema(made)->history.is_true(behaviors::kHeld));
}

}  // namespace
}  // namespace osm::behaviors
