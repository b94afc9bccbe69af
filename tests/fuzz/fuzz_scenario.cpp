// libFuzzer target: any bytes as a scenario file (sim/scenario.hpp): a scenario, or a
// ScenarioError naming the file, line and field, never a crash and never another exception.
// A scenario that loads is then placed in the ODE scene and stepped: nothing the loader lets
// through may make ODE fail (sim::PhysicsError from ODE's own checks) — only a refusal by name.
//
// Structure-aware: beside libFuzzer's byte mutations, the custom mutator swaps one value of the
// YAML for a value at the edge of what the loader must refuse or take (NaN, ±infinity, 0,
// negatives, huge and tiny numbers, a list or a mapping where a scalar belongs, a scalar where a
// list belongs), so the fuzzer spends its time on values rather than on YAML syntax.
#include <array>
#include <cctype>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "hal/kinematics.hpp"
#include "sim/scenario.hpp"
#include "sim/scenario_world.hpp"
#include "sim/scene.hpp"

extern "C" std::size_t LLVMFuzzerMutate(std::uint8_t* data, std::size_t size, std::size_t max);

namespace {

constexpr std::array<std::string_view, 22> kEdges = {".nan",
                                                     ".inf",
                                                     "-.inf",
                                                     "0",
                                                     "-0",
                                                     "-1",
                                                     "1e308",
                                                     "-1e308",
                                                     "1e-300",
                                                     "4294967296",
                                                     "99999999999999999999",
                                                     "0.0000001",
                                                     "7",
                                                     "-7",
                                                     "[]",
                                                     "{}",
                                                     "[1, 2, 3]",
                                                     "[.nan, .nan]",
                                                     "{a: 1}",
                                                     "\"\"",
                                                     "x",
                                                     "null"};

// Where the values are: after ": ", after "[" or ", " inside a flow list.
std::size_t value_start(std::string_view text, std::size_t from) {
  for (std::size_t i = from; i + 1 < text.size(); ++i) {
    const bool after_colon = text[i] == ':' && text[i + 1] == ' ';
    const bool in_list = (text[i] == '[' || text[i] == ',') && text[i + 1] != '\n';
    if (after_colon || in_list) {
      std::size_t v = i + 1;
      while (v < text.size() && text[v] == ' ') ++v;
      if (v < text.size() && text[v] != '\n') return v;
    }
  }
  return std::string_view::npos;
}

// The end of the scalar that starts at `v` (a flow list or mapping as one value).
std::size_t value_end(std::string_view text, std::size_t v) {
  if (text[v] == '[' || text[v] == '{') {
    const char close = text[v] == '[' ? ']' : '}';
    const std::size_t e = text.find(close, v);
    return e == std::string_view::npos ? text.size() : e + 1;
  }
  std::size_t e = v;
  while (e < text.size() && std::strchr(",]}\n", text[e]) == nullptr) ++e;
  return e;
}

const osm::hal::RobotModel& model() {
  static const osm::hal::RobotModel m =
      osm::hal::RobotModel::load(std::string(OSM_SOURCE_DIR) + "/sim/models/trisk.urdf");
  return m;
}

}  // namespace

extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size,
                                               std::size_t max, unsigned int seed) {
  if (seed % 3 == 0 || size == 0) return LLVMFuzzerMutate(data, size, max);
  std::string text(reinterpret_cast<const char*>(data), size);
  // The (seed / 3)-th value, counting round the file.
  std::size_t count = 0;
  for (std::size_t at = value_start(text, 0); at != std::string::npos;
       at = value_start(text, at + 1)) {
    ++count;
  }
  if (count == 0) return LLVMFuzzerMutate(data, size, max);
  std::size_t at = value_start(text, 0);
  for (std::size_t k = (seed / 3) % count; k > 0; --k) at = value_start(text, at + 1);
  const std::string_view edge = kEdges[(seed / 7) % kEdges.size()];
  text.replace(at, value_end(text, at) - at, edge);
  if (text.size() > max) return LLVMFuzzerMutate(data, size, max);
  std::memcpy(data, text.data(), text.size());
  return text.size();
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string file = "/nonexistent/fuzz.yaml";
  osm::sim::Scenario scenario;
  try {
    scenario =
        osm::sim::parse_scenario(std::string(reinterpret_cast<const char*>(data), size), file);
  } catch (const osm::sim::ScenarioError& e) {
    if (std::string(e.what()).rfind(file, 0) != 0) __builtin_trap();
    return 0;
  }
  try {
    osm::sim::Scene scene(model());
    osm::sim::place_objects(scenario, scenario.seed, scene);
    for (const osm::sim::Event& e : scenario.events) {
      if (e.kind == osm::sim::Event::Kind::AddObject) scene.add_object(e.object);
    }
    for (int i = 0; i < 5; ++i) scene.step();
  } catch (const osm::sim::ScenarioError& e) {
    if (std::string(e.what()).rfind(file, 0) != 0) __builtin_trap();  // (two placed in one)
  } catch (const osm::sim::PhysicsError& e) {
    // ODE refused what the loader took; a diverging physics from an edge value is not sought.
    if (std::string(e.what()).find("the physics (ODE) failed") != std::string::npos)
      __builtin_trap();
  } catch (const osm::LogicError&) {
    // An added object with the id of one already there: the runner refuses it when it fires.
  }
  return 0;
}
