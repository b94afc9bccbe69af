// behaviors: objects become schemas from pixels (thesis §3.3.1 "New Schema Creation", §4.7.2) —
// a schema for an object that appears, its visual position unknown once it is gone and then
// the schema forgotten; none for a region that lasts one frame; the occlusion zone keeps an
// object's schema and old data while the arm is over it; table locations within 1 cm of truth
// across the workspace, and on the top of another object for one put there; colours right; every
// token of a Token Test board named and located right.
#include <gtest/gtest.h>

#include <cmath>

#include "behaviors/belief_read.hpp"
#include "engine/core/awaitables.hpp"
#include "sim/board.hpp"
#include "trisk_world.hpp"

namespace osm::behaviors {
namespace {

struct Perception : TriskWorld {
  void SetUp() override { start(); }
  std::vector<const Schema*> objects() const {
    std::vector<const Schema*> out;
    for (const auto& [id, s] : engine.belief().schemas()) {
      if (s.type == SchemaType::Object) out.push_back(&s);
    }
    return out;
  }
  static std::optional<Eigen::Vector3d> location(const Schema& s) {
    const HistoryEntry* e = s.history.latest(behaviors::kLocation);
    const Vector* v = e ? std::get_if<Vector>(&e->attribute()->value) : nullptr;
    if (!v) return std::nullopt;
    return Eigen::Vector3d((*v)[0], (*v)[1], (*v)[2]);
  }
  // The object schema whose location is nearest the object's true position, within 5 cm.
  const Schema* tracking(const std::string& object) const {
    const Eigen::Vector3d truth = body.scene().object(object)->pose.translation();
    const Schema* best = nullptr;
    double nearest = 0.05;
    for (const Schema* s : objects()) {
      const auto at = location(*s);
      if (at && (at->head<2>() - truth.head<2>()).norm() < nearest) {
        nearest = (at->head<2>() - truth.head<2>()).norm();
        best = s;
      }
    }
    return best;
  }
  // That `id`, standing on another, is believed to stand `support` above the table (within 1 cm)
  // and is located within 1 cm of where it is.
  void expect_seen_standing(const std::string& id, double support) const {
    const Eigen::Vector3d truth = body.scene().object(id)->pose.translation();
    ASSERT_GT(truth.z(), support + 0.01) << id << " stands on another";
    const Schema* s = tracking(id);
    ASSERT_NE(s, nullptr) << id;
    EXPECT_NEAR(support_of(engine.belief(), s->id), support, 0.01) << id;
    EXPECT_LT((location(*s)->head<2>() - truth.head<2>()).norm(), 0.01) << id;
  }
  static std::string text(const Schema& s, const char* field) {
    const HistoryEntry* e = s.history.latest(field);
    const std::string* v = e ? std::get_if<std::string>(&e->attribute()->value) : nullptr;
    return v ? *v : "";
  }
};

TEST_F(Perception, AnObjectThatAppearsGetsASchemaAndIsForgottenWhenItGoes) {
  run(1.5);
  EXPECT_TRUE(objects().empty()) << "an empty table has no objects";
  body.scene().add_object({.id = "cup",
                           .shape = sim::Shape::Cylinder,
                           .size = {0.03, 0, 0.06},
                           .color = "blue",
                           .at = {0.5, 0.1}});
  run(2.0);
  ASSERT_EQ(objects().size(), 1u);
  const Schema* cup = tracking("cup");
  ASSERT_NE(cup, nullptr);
  EXPECT_EQ(text(*cup, "color"), "blue");
  const SchemaId id = cup->id;
  body.scene().remove_object("cup");
  run(3.5);  // lost_after = 3 s
  ASSERT_NE(engine.belief().schema(id), nullptr);
  EXPECT_EQ(text(*engine.belief().schema(id), "visual_position"), "unknown");
  run(2.5);  // forget_after = 2 s
  EXPECT_EQ(engine.belief().schema(id), nullptr) << "the object left; its schema is deleted";
  EXPECT_TRUE(objects().empty());
}

TEST_F(Perception, ARegionThatLastsOneFrameGetsNoSchema) {
  run(1.5);
  body.scene().add_object({.id = "flash", .color = "yellow", .at = {0.45, -0.1}});
  run(0.1);  // one frame at 10 frames a second
  body.scene().remove_object("flash");
  run(3.0);
  EXPECT_TRUE(objects().empty());
  // The segmentation process did see it.
  bool seen = false;
  for (const auto& [pid, h] : engine.belief().unbound_histories()) {
    for (const HistoryEntry* e : h.since(behaviors::kRegions, 0)) {
      seen = seen || !std::get<Vector>(e->attribute()->value).empty();
    }
  }
  EXPECT_TRUE(seen);
}

TEST_F(Perception, TheArmOverAnObjectKeepsItsSchemaAndItsOldData) {
  body.scene().add_object({.id = "block", .color = "green", .at = {0.45, 0.0}});
  run(2.0);
  const Schema* block = tracking("block");
  ASSERT_NE(block, nullptr);
  const SchemaId id = block->id;
  // The hand comes down over the block, hides it for 6 s (longer than lost_after), and leaves.
  const hal::CommandState& over =
      body.arm().move_to(hal::from_above({0.45, 0.0, 0.12}), seconds(1));
  while (over.running()) engine.tick();
  ASSERT_TRUE(over.done()) << over.reason;
  const Tick arrived = engine.now();
  run(6.0);
  const Schema* still = engine.belief().schema(id);
  ASSERT_NE(still, nullptr) << "the schema survives the occlusion";
  EXPECT_NE(text(*still, "visual_position"), "unknown");
  EXPECT_LT(still->history.latest(behaviors::kVisualPosition)->tick, arrived)
      << "no new data was taken in the occlusion zone";
  EXPECT_EQ(objects().size(), 1u) << "no tracker for the arm's own regions";
  body.arm().move_joints({hal::kArmHome.begin(), hal::kArmHome.end()}, milliseconds(1500));
  run(3.0);
  ASSERT_NE(engine.belief().schema(id), nullptr);
  EXPECT_GT(engine.belief().schema(id)->history.latest(behaviors::kVisualPosition)->tick,
            arrived + 600)
      << "tracking resumes when the arm has gone";
  EXPECT_EQ(objects().size(), 1u);
}

Behavior Idle(ProcessRef) {
  for (;;) co_await next_tick();
}

// §4.5.3, §4.8: the mean-shift module goes to the object an action targets; it follows the
// object as it is carried, and the object's location follows it.
TEST_F(Perception, MeanShiftFollowsTheObjectAnActionTargets) {
  body.scene().add_object({.id = "cup",
                           .shape = sim::Shape::Cylinder,
                           .size = {0.03, 0, 0.08},
                           .color = "blue",
                           .at = {0.40, -0.20}});
  body.scene().add_object({.id = "ball",
                           .shape = sim::Shape::Sphere,
                           .size = {0.03, 0, 0},
                           .color = "red",
                           .at = {0.55, 0.10}});
  run(2.0);
  const Schema* cup = tracking("cup");
  const Schema* ball = tracking("ball");
  ASSERT_NE(cup, nullptr);
  ASSERT_NE(ball, nullptr);
  EXPECT_EQ(engine.holder("meanshift"), kNoProcess) << "no action, no mean shift";
  engine.define({.name = "Carry",
                 .kind = ProcessKind::Action,
                 .slots = {{"obj", SchemaType::Object}},
                 .function = Idle});
  engine.instantiate("Carry", {cup->id}, 0.6);
  run(0.5);
  const ProcessId holder = engine.holder("meanshift");
  ASSERT_NE(holder, kNoProcess);
  EXPECT_TRUE(cup->processes.contains(holder));
  for (int i = 0; i < 20; ++i) {  // carried 1 cm every 100 ms
    const Eigen::Vector3d at = body.scene().object("cup")->pose.translation();
    body.scene().set_object_pose("cup", {at.x(), at.y() + 0.01, at.z()}, 0);
    run(0.1);
  }
  const HistoryEntry* confidence = cup->history.latest(behaviors::kMeanshiftConfidence);
  ASSERT_NE(confidence, nullptr);
  EXPECT_GE(std::get<double>(confidence->attribute()->value), 0.5);
  EXPECT_GE(cup->history.latest(behaviors::kMeanshiftPosition)->tick, engine.now() - 10);
  const Eigen::Vector3d truth = body.scene().object("cup")->pose.translation();
  EXPECT_LT((location(*cup)->head<2>() - truth.head<2>()).norm(), 0.015);
  EXPECT_EQ(ball->history.latest(behaviors::kMeanshiftPosition), nullptr);
}

bool facing(const hal::Arm& neck, const std::array<double, 2>& pose) {
  return std::abs(neck.positions()[0] - pose[0]) < 0.05 &&
         std::abs(neck.positions()[1] - pose[1]) < 0.05;
}

// §4.7.3: spoken to, the robot looks at the person, then back at the table; what was out of
// view meanwhile is not taken for gone.
TEST_F(Perception, SpokenToItLooksAtThePersonAndBack) {
  body.scene().add_object({.id = "block", .color = "yellow", .at = {0.45, 0.1}});
  run(2.0);
  ASSERT_EQ(objects().size(), 1u);
  const SchemaId block = objects()[0]->id;
  body.speech().hear("hello robot");
  run(2.2);  // the tilt turns at most 0.9 rad/s
  EXPECT_TRUE(facing(body.neck(), hal::kLookAtPerson));
  bool heard = false;
  for (const auto& [pid, h] : engine.belief().unbound_histories()) {
    const HistoryEntry* e = h.latest(behaviors::kHeard);
    heard = heard || (e && std::get<std::string>(e->attribute()->value) == "hello robot");
  }
  EXPECT_TRUE(heard);
  run(2.0);  // the table out of view for more than lost_after
  EXPECT_FALSE(facing(body.neck(), hal::kLookAtTable));
  ASSERT_NE(engine.belief().schema(block), nullptr);
  EXPECT_NE(text(*engine.belief().schema(block), "visual_position"), "unknown");
  run(3.5);
  EXPECT_TRUE(facing(body.neck(), hal::kLookAtTable));
  run(1.0);
  EXPECT_GT(engine.belief().schema(block)->history.latest(behaviors::kVisualPosition)->tick,
            engine.now() - 20)
      << "seen again";
}

// As the neck tilts up to the person the objects slide out at the image's bottom edge: the cut
// regions do not move them (their centroids would read them a few centimetres nearer).
TEST_F(Perception, TurningAwayLeavesObjectsWhereTheyWere) {
  body.scene().add_object({.id = "near", .color = "red", .at = {0.45, 0.0}});
  body.scene().add_object({.id = "far", .color = "blue", .at = {0.56, -0.15}});
  run(2.0);
  ASSERT_EQ(objects().size(), 2u);
  const Schema* near = tracking("near");
  const Schema* far = tracking("far");
  ASSERT_TRUE(near && far);
  const SchemaId ids[] = {near->id, far->id};
  const Eigen::Vector3d before[] = {*location(*near), *location(*far)};
  body.speech().hear("hello robot");
  run(2.5);
  ASSERT_TRUE(facing(body.neck(), hal::kLookAtPerson));
  for (int i = 0; i < 2; ++i) {
    const Schema* s = engine.belief().schema(ids[i]);
    ASSERT_NE(s, nullptr);
    EXPECT_LT((location(*s)->head<2>() - before[i].head<2>()).norm(), 0.01) << i;
  }
}

// §5.2: Token Test tokens — large and small discs and cubes, at every yaw — across the nearer
// part of the workspace get the size their width on the table says and their colour, and most
// get a round or square shape.
// thesis §5.2: on Token Test boards laid out from seeds the test chose — dense (2 cm between
// neighbouring circles) and sparse — every token's colour, size and shape are right once the
// robot has looked, and it is located within a centimetre (the tops seen apart from the sides:
// vision/top_face.hpp).
struct TokenBoard : Perception, ::testing::WithParamInterface<std::pair<std::uint32_t, double>> {};

TEST_P(TokenBoard, EveryTokenIsNamedAndLocatedRight) {
  const auto [seed, gap] = GetParam();
  const std::vector<sim::ObjectSpec> board = sim::lay_out_board({.gap = gap}, seed);
  for (const sim::ObjectSpec& o : board) body.scene().add_object(o);
  run(3.0);
  EXPECT_EQ(objects().size(), board.size());
  double worst = 0;
  for (const sim::ObjectSpec& o : board) {
    const sim::TokenKind kind = *sim::token_of(o.id);
    const Schema* s = tracking(o.id);
    ASSERT_NE(s, nullptr) << o.id;
    EXPECT_EQ(text(*s, "color"), kind.color) << o.id;
    EXPECT_EQ(text(*s, "size"), kind.large ? "large" : "small") << o.id;
    EXPECT_EQ(text(*s, "shape"), kind.square ? "block" : "cylinder") << o.id;
    const double err = (location(*s)->head<2>() - o.at).norm();
    EXPECT_LT(err, 0.01) << o.id;
    worst = std::max(worst, err);
  }
  RecordProperty("worst_location_error_mm", std::to_string(worst * 1000));
}
INSTANTIATE_TEST_SUITE_P(Boards, TokenBoard,
                         ::testing::Values(std::pair{2024u, 0.02}, std::pair{2025u, 0.02},
                                           std::pair{2026u, 0.04}));

// §4.7.2, §4.9: an object standing on another whose top it hides shows its side's foot against
// that one's side, not the table: vision measures the lower one down to its own foot and writes
// that the upper one stands on its top (`support`), where the upper one is located from then on
// — lined up with the lower one or turned on it. Without it the upper one's top was taken to be
// at the table's plane plus its height and it was located 4 cm further off.
TEST_F(Perception, AnObjectOnAnotherIsSeenStandingOnItsTop) {
  body.scene().add_object({.id = "under", .color = "blue", .at = {0.45, -0.1}});
  body.scene().add_object({.id = "top", .color = "red", .at = {0.45, -0.1}, .bottom = 0.0501});
  body.scene().add_object({.id = "under2", .color = "green", .at = {0.5, 0.12}, .yaw = 0.3});
  body.scene().add_object(
      {.id = "top2", .color = "yellow", .at = {0.5, 0.12}, .yaw = -0.2, .bottom = 0.0501});
  run(3.0);
  EXPECT_EQ(objects().size(), 4u);
  for (const char* id : {"top", "top2"}) expect_seen_standing(id, 0.05);
}

// §4.7.2: a smaller object standing on a larger one shows its side's foot against the larger
// one's lit top, which shows on both sides of it further back — a nearer object's top, hiding
// the foot of one behind it, ends at that foot. The smaller one is seen standing on the larger
// one's top; the larger one's top, mostly covered, tells nothing of its shape (a square one is
// not taken for round). A small block behind a larger one, on the table, stays on the table.
TEST_F(Perception, ASmallerObjectOnALargerOneIsSeenStandingOnItsTop) {
  const Eigen::Vector3d small(0.03, 0.03, 0.03);
  body.scene().add_object({.id = "under", .color = "white", .at = {0.45, -0.1}});
  body.scene().add_object(
      {.id = "top", .size = small, .color = "red", .at = {0.45, -0.1}, .bottom = 0.0501});
  body.scene().add_object({.id = "under2", .color = "blue", .at = {0.5, 0.12}, .yaw = 0.3});
  body.scene().add_object({.id = "top2",
                           .size = small,
                           .color = "yellow",
                           .at = {0.505, 0.115},
                           .yaw = -0.2,
                           .bottom = 0.0501});
  body.scene().add_object({.id = "front", .color = "green", .at = {0.40, -0.3}});
  body.scene().add_object({.id = "behind", .size = small, .color = "red", .at = {0.45, -0.3}});
  run(3.0);
  EXPECT_EQ(objects().size(), 6u);
  for (const char* id : {"top", "top2"}) expect_seen_standing(id, 0.05);
  for (const char* id : {"under", "under2"}) {
    const Schema* s = tracking(id);
    ASSERT_NE(s, nullptr) << id;
    EXPECT_NE(text(*s, "shape"), "cylinder") << id << "'s covered top is not taken for round";
  }
  const Schema* behind = tracking("behind");
  ASSERT_NE(behind, nullptr);
  EXPECT_NEAR(support_of(engine.belief(), behind->id), 0.0, 0.005) << "it stands on the table";
}

// §4.7.2: seen standing on a pile, the same pixels are further along their rays: the tracker
// expects its object there from then on. Without it, the top of a three-high pile, 10 cm up,
// was taken for a new object every time it was seen so, and its schemas came and went.
TEST_F(Perception, TheTopOfAThreeHighPileStaysOneObject) {
  body.scene().add_object({.id = "bottom", .color = "white", .at = {0.52, -0.08}});
  body.scene().add_object(
      {.id = "middle", .color = "green", .at = {0.52, -0.08}, .bottom = 0.0501});
  body.scene().add_object({.id = "top", .color = "blue", .at = {0.52, -0.08}, .bottom = 0.1002});
  run(6.0);
  EXPECT_EQ(objects().size(), 3u);
  expect_seen_standing("top", 0.10);
  ASSERT_NE(tracking("top"), nullptr);
  EXPECT_EQ(text(*tracking("top"), "color"), "blue");
}

TEST_F(Perception, TableLocationsAreWithinOneCentimetreAcrossTheWorkspace) {
  int n = 0;
  for (double x = 0.30; x <= 0.701; x += 0.1) {
    for (double y = -0.30; y <= 0.301; y += 0.15) {
      body.scene().add_object(
          {.id = "o" + std::to_string(n++),
           .shape = n % 2 ? sim::Shape::Box : sim::Shape::Sphere,
           .size = n % 2 ? Eigen::Vector3d(0.04, 0.04, 0.04) : Eigen::Vector3d(0.02, 0, 0),
           .color = n % 3 ? "red" : "blue",
           .at = {x, y}});
    }
  }
  run(3.0);
  EXPECT_EQ(objects().size(), static_cast<std::size_t>(n));
  double worst = 0;
  for (int i = 0; i < n; ++i) {
    const std::string id = "o" + std::to_string(i);
    const Schema* s = tracking(id);
    ASSERT_NE(s, nullptr) << id;
    const Eigen::Vector3d truth = body.scene().object(id)->pose.translation();
    const double err = (location(*s)->head<2>() - truth.head<2>()).norm();
    worst = std::max(worst, err);
    EXPECT_LT(err, 0.01) << id << " at (" << truth.x() << ", " << truth.y() << ")";
  }
  RecordProperty("worst_location_error_mm", std::to_string(worst * 1000));
}

}  // namespace
}  // namespace osm::behaviors
