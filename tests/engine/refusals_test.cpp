// The engine's refusals (engine/base/errors.hpp): each misuse of its interface is a LogicError
// whose message names what was wrong, word for word as the embedding program's author reads it;
// a write to a history the process may not write is a PermissionError, also a LogicError. A
// parameter read as the wrong type is refused when it compiles (engine/core/parameters.hpp).
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "fixtures.hpp"

namespace osm {
namespace {

using test::define;
using test::define_coordination;

Behavior Idle(ProcessRef) {
  for (;;) co_await next_tick();
}

// What `call` throws: its message, and whether it is a LogicError.
std::string refusal(const std::function<void()>& call, bool* logic = nullptr) {
  try {
    call();
  } catch (const LogicError& e) {
    if (logic) *logic = true;
    return e.what();
  } catch (const std::exception& e) {
    if (logic) *logic = false;
    return std::string("not a LogicError: ") + e.what();
  }
  return "no refusal";
}

TEST(Refusals, EachMisuseOfTheEngineIsALogicErrorThatSaysWhat) {
  Engine e;
  define_coordination(e);
  define(e, "Idle", Idle);
  define(e, "Hold", Idle, {}, ProcessKind::Action, {{"obj", SchemaType::Object}});
  const SchemaId place = e.create_schema(SchemaType::Location, "place", "Coord");
  const ProcessId idle = e.instantiate("Idle");
  const struct {
    std::function<void()> call;
    std::string message;
  } cases[] = {
      {[&] { e.instantiate("Idel"); }, "unknown behavior class 'Idel'"},
      {[&] { e.instantiate("Idle", {place}); },
       "behavior class 'Idle' has 0 binding slots, given 1"},
      {[&] { e.instantiate("Hold", {99}); }, "binding slot 'obj' of 'Hold': no schema 99"},
      {[&] { e.instantiate("Hold", {place}); },
       "binding slot 'obj' of 'Hold' takes an object schema"},
      {[&] { e.instantiate("Idle", {}, 0, 77); }, "owner: no process 77"},
      {[&] { e.cancel(77); }, "cancel: no process 77"},
      {[&] { e.rebind(idle, 0, place); }, "rebind: no such binding slot"},
      {[&] { e.release(idle); }, "release: process is still running"},
      {[&] { e.create_schema(SchemaType::Object, "x", "Idle"); },
       "'Idle' is not a coordination class with one binding slot"},
      {[&] { e.delete_schema(99); }, "delete_schema: no schema 99"},
      {[&] { e.merge_schemas(place, place); },
       "merge_schemas: needs two different existing schemas"},
      {[&] { e.resolve_reference(place, place); },
       "resolve_reference: needs a reference schema and an object schema"},
      {[&] { define(e, "Idle", Idle); }, "behavior class 'Idle' is already defined"},
      {[&] { define(e, "", Idle); }, "behavior class needs a name"},
      {[&] { define(e, "Empty", nullptr); }, "behavior class 'Empty' has no behavior function"},
      {[&] { e.write(idle, place, "color", std::string("red")); },
       "process " + std::to_string(idle) + " (Idle) is not bound to schema " +
           std::to_string(place) + " and may not write 'color' to its history"},
  };
  for (const auto& c : cases) {
    bool logic = false;
    EXPECT_EQ(refusal(c.call, &logic), c.message);
    EXPECT_TRUE(logic) << c.message;
  }
}

TEST(Refusals, APermissionErrorIsALogicErrorAndARuntimeErrorIsNot) {
  EXPECT_TRUE((std::is_base_of_v<LogicError, PermissionError>));
  EXPECT_TRUE((std::is_base_of_v<std::logic_error, LogicError>));
  EXPECT_TRUE((std::is_base_of_v<std::runtime_error, RuntimeError>));
  EXPECT_FALSE((std::is_base_of_v<LogicError, RuntimeError>));
  EXPECT_EQ(refusal([] { throw RuntimeError("a file"); }), "not a LogicError: a file");
}

// A parameter's handle carries its type: a flag read as a number (or a number as a flag) does not
// compile; a flag is set and traced as 1 or 0, and read back as a flag.
constexpr Parameter<bool> kShows{"shows"};
constexpr Parameter<double> kScale{"scale"};
template <class P, class V>
constexpr bool readable_as = requires(const ParameterTable& t, P p, V v) {
  t.get(p, v);
};
static_assert(readable_as<Parameter<bool>, bool> && readable_as<Parameter<double>, double>);
static_assert(!readable_as<Parameter<bool>, double> && !readable_as<Parameter<double>, bool>);

TEST(Parameters, AFlagIsSetAsANumberAndReadBackAsAFlag) {
  Engine e;
  test::EventWatch events(e);
  EXPECT_FALSE(e.parameters().get(kShows, false));
  e.set_parameter(kShows, true);
  e.set_parameter(kScale, 2.5);
  EXPECT_TRUE(e.parameters().get(kShows, false));
  EXPECT_EQ(e.parameters().get(kScale, 1.0), 2.5);
  EXPECT_EQ(e.parameters().find("shows"), 1.0) << "the same table, by name";
  e.set_parameter(kShows, std::nullopt);
  EXPECT_FALSE(e.parameters().find(kShows).has_value());
  using Set = std::pair<std::string, std::optional<double>>;
  EXPECT_EQ(events.parameters, (std::vector<Set>{{"shows", 1.0}, {"scale", 2.5}, {"shows", {}}}))
      << "traced as a number, 1; the default restored";
}

}  // namespace
}  // namespace osm
