// The trace (engine/trace/trace.hpp): JSON Lines with stable formatting, a stable FNV-1a hash, and
// the determinism guarantee — the same run twice gives the same bytes.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "fixtures.hpp"

namespace osm {
namespace {

using test::define;
using test::define_coordination;
using test::run;

constexpr Field<double> kSize{"size"};

TEST(Trace, HashIsStandardFnv1a64) {
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ULL);
}

TEST(Trace, FieldsAreWrittenAsJson) {
  std::string out;
  const std::vector<std::uint32_t> ids{3, 4};
  FieldWriter(out)
      .num("n", -2)
      .real("x", 0.1)
      .str("s", "a\"b\n")
      .value("v", Vector{1.5, 2})
      .ids("ids", ids)
      .flag("ok", true)
      .real("bad", std::nan(""))
      .hash("h", 0xab);
  EXPECT_EQ(out,
            ",\"n\":-2,\"x\":0.1,\"s\":\"a\\\"b\\n\",\"v\":[1.5,2],\"ids\":[3,4],\"ok\":true,"
            "\"bad\":\"nan\",\"h\":\"00000000000000ab\"");
}

TEST(Trace, EventsAreOneJsonObjectPerLineAndReachTheListenerTyped) {
  Trace t;
  t.keep_text(true);
  std::vector<std::string> seen;
  t.listen([&](const Traced& e) {
    const auto* f = std::get_if<events::ProcessFinished>(&e.event);
    seen.push_back(std::to_string(e.tick) + (f ? " finished " + std::string(f->reason) : " other"));
    EXPECT_EQ(e.record, t.text().substr(t.text().size() - e.record.size()));
  });
  const Value result = 2.5;
  t.emit(7, events::ProcessFinished{.pid = 4, .ok = false, .reason = "lost resource arm"});
  t.emit(8, events::ProcessFinished{.pid = 5, .ok = true, .reason = "unused", .value = &result});
  t.emit(9, events::SchemaMerged{.kept = 2, .absorbed = 3});
  EXPECT_EQ(t.text(),
            "{\"t\":7,\"ev\":\"process.finished\",\"pid\":4,\"ok\":false,"
            "\"reason\":\"lost resource arm\"}\n"
            "{\"t\":8,\"ev\":\"process.finished\",\"pid\":5,\"ok\":true,\"value\":2.5}\n"
            "{\"t\":9,\"ev\":\"schema.merged\",\"kept\":2,\"absorbed\":3}\n");
  EXPECT_EQ(seen, (std::vector<std::string>{"7 finished lost resource arm", "8 finished unused",
                                            "9 other"}));
  EXPECT_EQ(t.hash(), fnv1a64(t.text()));
  EXPECT_EQ(t.events(), 3u);
}

TEST(Trace, EveryKindHasItsName) {
  EXPECT_EQ(name(EventKind::ProcessCreated), "process.created");
  EXPECT_EQ(name(EventKind::SpeechOut), "speech.out");
  EXPECT_EQ(name(kind_of(events::PlanRootEnded{})), "plan.root_ended");
  EXPECT_EQ(fields_text(events::SchemaDeleted{.schema = 4}), "\"schema\":4");
}

Behavior Busy(ProcessRef self, int seed) {
  const SchemaId obj = self.binding(0);
  for (int i = 0;; ++i) {
    self.write(obj, kSize, static_cast<double>((seed * 31 + i * 17) % 97) / 7.0);
    if (i % 3 == 0) self.spawn("Blip", {obj});
    co_await delay(milliseconds(10 + 10 * (seed % 3)));
  }
}

Behavior Blip(ProcessRef) {
  co_await next_tick();
  co_return Outcome::success();
}

Behavior Arm(ProcessRef) {
  for (;;) co_await next_tick();
}

// A small but busy run: schemas, writes, spawning, resource contention with changing
// priorities, a deletion and a merge.
std::string scripted_run(int variant) {
  Engine e;
  e.trace().keep_text(true);
  define_coordination(e);
  define(e, "Busy", [](ProcessRef s) { return Busy(s, static_cast<int>(s.id())); }, {},
         ProcessKind::Sensory, {{"obj", SchemaType::Object}});
  define(e, "Blip", Blip, {}, ProcessKind::Action, {{"obj", {}}});
  define(e, "Arm", Arm, {"arm"});
  std::vector<SchemaId> objs;
  for (int i = 0; i < 4; ++i) {
    objs.push_back(e.create_schema(SchemaType::Object, "obj", "Coord"));
    e.instantiate("Busy", {objs.back()});
  }
  std::vector<ProcessId> arms;
  for (int i = 0; i < 3; ++i) arms.push_back(e.instantiate("Arm", {}, 0.3));
  for (int t = 0; t < 60; ++t) {
    e.set_priority(arms[static_cast<std::size_t>(t / 7 % 3)], 0.3 + 0.01 * (t % 11) + variant);
    if (t == 20) e.delete_schema(objs[1]);
    if (t == 30) e.merge_schemas(objs[0], objs[2]);
    e.tick();
  }
  return e.trace().text();
}

// A trace is valid UTF-8 whatever a string held: well-formed UTF-8 as it is, every byte that
// is not (a stray continuation, a cut sequence, an overlong form, a surrogate) as U+FFFD.
TEST(Trace, StringsThatAreNotUtf8BecomeReplacementCharacters) {
  std::string out;
  append_json_string(out, "син\xff\x80ий \xe2\x82 \xc0\xaf \xed\xa0\x80 ok");
  EXPECT_EQ(out, "\"син\\ufffd\\ufffdий \\ufffd\\ufffd \\ufffd\\ufffd \\ufffd\\ufffd\\ufffd ok\"");
  out.clear();
  append_json_string(out, "\xf0\x9f\x99\x82 \xc3\xa9");
  EXPECT_EQ(out, "\"\xf0\x9f\x99\x82 \xc3\xa9\"");
}

TEST(Trace, SameRunTwiceGivesIdenticalBytes) {
  const std::string first = scripted_run(0);
  const std::string second = scripted_run(0);
  EXPECT_GT(first.size(), 1000u);
  EXPECT_EQ(first, second);
  EXPECT_NE(first, scripted_run(1)) << "the trace must see a change in what happened";
}

}  // namespace
}  // namespace osm
