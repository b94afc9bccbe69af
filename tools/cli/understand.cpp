// `osm understand`: what the robot makes of utterances, without running the body (thesis §3.5) —
// the Trisk language processes on an engine whose body is a still snapshot (hal/snapshot_body.hpp:
// the neck on the table, the arm at home, no camera), with an object schema for each object of a
// scene, categorised as the robot's vision would (colour, shape, size, location, the widths and
// height it measures). Each utterance is heard in turn, the engine ticks `kSettle`, and what the
// Language process did is read back: whether it parsed (and the tree), the requests it stands
// for (understanding.hpp), the objects each phrase refers to on the scene (the first request's as
// the robot bound them, the rest as its references would resolve now), and what it said. The
// scene's objects are read from the scenario file: this command is a tool for people and tests,
// not a part of the robot.
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "behaviors/belief_read.hpp"
#include "behaviors/data_dir.hpp"
#include "behaviors/referents.hpp"
#include "behaviors/trisk.hpp"
#include "behaviors/understanding.hpp"
#include "engine/core/awaitables.hpp"
#include "engine/planning/planning.hpp"
#include "engine/trace/trace.hpp"
#include "hal/snapshot_body.hpp"
#include "sim/board.hpp"
#include "sim/scenario.hpp"
#include "sim/token_test.hpp"
#include "tools/cli/args.hpp"
#include "tools/cli/commands.hpp"
#include "tools/cli/data.hpp"

namespace osm::cli {
namespace {

constexpr const char* kUsage =
    "usage: osm understand TEXT... [--scene FILE | --board large|all] [--seed S] [--json]\n"
    "       osm understand --items FILE [--seed S] [--json]\n"
    "\n"
    "What the robot makes of each utterance, without running the body: whether it parsed, the\n"
    "requests it stands for, the objects each noun phrase refers to on the scene (by the scene's\n"
    "ids), and what the robot says. The utterances are heard one after another by one robot, so\n"
    "\"it\", \"again\" and \"the other one\" refer back. The robot sees the scene's objects as\n"
    "its vision would categorise them (it does not move).\n"
    "  --scene FILE   the objects (and board) of a scenario file, laid out from its seed\n"
    "  --board B      a Token Test board: large (the 10 large tokens, the default) or all (20)\n"
    "  --seed S       the layout's seed (default: the scenario's, or 1)\n"
    "  --items FILE   every item of a corpus file (scenarios/language/README.md), each on a fresh\n"
    "                 robot with its board: each utterance and whether it was understood, and\n"
    "                 how many were, by kind\n"
    "  --json         one JSON object a line: utterance, parsed, tree, requests [{fragment,\n"
    "                 phrases [{text, refers_to}], place}], said\n"
    "Exit status: 0 every utterance was understood, 1 one was not, 2 bad usage or input.\n";

// Ticks after each utterance: its references resolve, an order is judged after the first look.
constexpr int kSettle = 150;

Behavior Given(ProcessRef) {
  for (;;) co_await next_tick();
}

// The categories and measures the robot's vision gives an object (behaviors/object_schemas.cpp).
std::string shape_of(sim::Shape s) {
  switch (s) {
    case sim::Shape::Box: return "block";
    case sim::Shape::Sphere: return "ball";
    case sim::Shape::Cylinder: return "cylinder";
    case sim::Shape::Apple: return "apple";
  }
  return "block";
}

// The robot over a still body, seeing `objects`.
struct Listener {
  Listener(const hal::RobotModel& model, std::shared_ptr<const behaviors::TriskModels> models,
           const std::vector<sim::ObjectSpec>& objects)
      : body(model, hal::Intrinsics{}), snapshot(hal::sized_snapshot(model)) {
    engine.attach(&body);
    planning = std::make_unique<Planning>(engine);
    trisk =
        behaviors::start_trisk(engine, body.robot(), std::move(models), planning.get(), {"social"});
    engine.define({.name = "GivenObject",
                   .kind = ProcessKind::Coordination,
                   .slots = {{"obj", SchemaType::Object}},
                   .function = Given});
    for (std::size_t j = 0; j < snapshot.neck.q.size() && j < 2; ++j) {
      snapshot.neck.q[j] = hal::kLookAtTable[j];
    }
    for (std::size_t j = 0; j < snapshot.arm.q.size() && j < hal::kArmHome.size(); ++j) {
      snapshot.arm.q[j] = hal::kArmHome[j];
    }
    for (const sim::ObjectSpec& o : objects) see(o);
    tick(10);
  }

  void see(const sim::ObjectSpec& o) {
    const SchemaId s = engine.create_schema(SchemaType::Object, o.id, "GivenObject");
    const ProcessId coord = engine.belief().schema(s)->coordinator;
    const bool round = o.shape != sim::Shape::Box;
    const double width = round ? 2 * o.size.x() : std::min(o.size.x(), o.size.y());
    const double length = round ? width : std::max(o.size.x(), o.size.y());
    const double height = sim::height_of(o);
    engine.write(coord, s, behaviors::kColor.name, o.color);
    engine.write(coord, s, behaviors::kShape.name, shape_of(o.shape));
    engine.write(coord, s, behaviors::kSize.name,
                 std::string(width >= trisk->config.large_width ? "large" : "small"));
    engine.write(coord, s, behaviors::kVisualWidth.name, width);
    engine.write(coord, s, behaviors::kVisualLength.name, length);
    engine.write(coord, s, behaviors::kVisualHeight.name, height);
    engine.write(coord, s, behaviors::kLocation.name,
                 Vector{o.at.x(), o.at.y(), o.bottom + height / 2});
    if (o.bottom > 0) engine.write(coord, s, behaviors::kSupport.name, o.bottom);
    ids[s] = o.id;
  }

  void tick(int n, const std::string& heard = {}) {
    for (int i = 0; i < n; ++i) {
      snapshot.heard.clear();
      if (i == 0 && !heard.empty()) snapshot.heard.push_back(heard);
      body.feed(snapshot);
      engine.tick();
    }
  }

  // The scene ids of the objects `phrase` refers to now.
  std::vector<std::string> refers_to(const behaviors::Phrase& phrase) const {
    const behaviors::Referents r = behaviors::resolve(engine.belief(), phrase, true);
    std::vector<std::string> out;
    if (r.referent != kNoSchema) return {name(r.referent)};
    for (SchemaId id : r.fit) out.push_back(name(id) + (r.ambiguous ? "?" : ""));
    return out;
  }
  std::string name(SchemaId id) const {
    const auto it = ids.find(id);
    return it == ids.end() ? "schema " + std::to_string(id) : it->second;
  }

  hal::SnapshotBody body;
  hal::SensorSnapshot snapshot;
  Engine engine;
  std::unique_ptr<Planning> planning;
  std::shared_ptr<behaviors::Trisk> trisk;
  std::map<SchemaId, std::string> ids;
};

struct Heard {
  std::string utterance;
  bool parsed = false;
  std::string tree;
  struct Phrase {
    std::string text;
    std::vector<std::string> refers_to;
  };
  struct Asked {
    std::string fragment, place;
    std::vector<Phrase> phrases;
  };
  std::vector<Asked> requests;
  std::vector<std::string> said;
  bool understood() const {
    for (const std::string& s : said) {
      if (s.starts_with("I don't know the word") || s.starts_with("I didn't understand") ||
          s.starts_with("I know \"") || s.starts_with("that is too long")) {
        return false;
      }
    }
    return parsed;
  }
};

// "(Utterance (Core …))": the tree's categories and words.
std::string bracketed(const ParseNode& n) {
  if (n.entry != nullptr) return "(" + n.category + " " + n.text + ")";
  std::string out = "(" + n.category;
  for (const ParseNode& c : n.children) out += " " + bracketed(c);
  return out + ")";
}

// The roots the social motivation supports now, newest last.
std::vector<ProcessId> social_roots(const Listener& l) {
  std::vector<ProcessId> out;
  for (ProcessId root : l.planning->roots()) {
    const PlanNode* n = l.planning->node(root);
    if (n && n->motivation == l.trisk->ids().social) out.push_back(root);
  }
  return out;
}

Heard hear(Listener& l, const std::string& utterance) {
  Heard h;
  h.utterance = utterance;
  const InteractionHistory* said = l.engine.belief().unbound_history(l.trisk->ids().language);
  const Tick before = l.engine.now();
  const std::vector<ProcessId> roots = social_roots(l);
  l.tick(kSettle, utterance);
  if (said == nullptr) said = l.engine.belief().unbound_history(l.trisk->ids().language);
  // What the Language process understood, as it took it (a word read as another, the request
  // within politeness it has no words for): its `understood` entry, parsed again for the tree.
  ParseResult r = l.trisk->parser.parse(utterance);
  const std::vector<const HistoryEntry*> understood =
      said ? said->since(behaviors::kUnderstood, before) : std::vector<const HistoryEntry*>{};
  if (!r.ok() && !understood.empty()) {
    r = l.trisk->parser.parse(*value_in(understood.back(), behaviors::kUnderstood));
  }
  h.parsed = r.ok();
  for (const HistoryEntry* e :
       said ? said->since(behaviors::kSay, before) : std::vector<const HistoryEntry*>{}) {
    h.said.push_back(*value_in(e, behaviors::kSay));
  }
  if (!r.ok()) return h;
  h.tree = bracketed(*r.tree);
  const behaviors::Understood u = behaviors::understand(*r.tree);
  // The first request as the robot bound it: its root's bindings (a new root since).
  std::vector<std::string> bound;
  for (ProcessId root : social_roots(l)) {
    if (std::find(roots.begin(), roots.end(), root) != roots.end()) continue;
    for (SchemaId s : l.engine.process(root)->bindings) {
      const Schema* schema = l.engine.belief().schema(s);
      bound.push_back(schema && schema->type == SchemaType::Object ? l.name(s) : "");
    }
    break;
  }
  for (std::size_t i = 0; i < u.sequence.size(); ++i) {
    const behaviors::Request& q = u.sequence[i];
    Heard::Asked a{q.fragment, q.place, {}};
    for (std::size_t k = 0; k < q.objects.size(); ++k) {
      std::vector<std::string> to = l.refers_to(q.objects[k]);
      if (i == 0 && k < bound.size() && !bound[k].empty()) to = {bound[k]};
      a.phrases.push_back({q.objects[k].text, to});
    }
    for (const std::optional<behaviors::Phrase>* p : {&q.landmark, &q.other}) {
      if (*p) a.phrases.push_back({(*p)->text, l.refers_to(**p)});
    }
    h.requests.push_back(std::move(a));
  }
  return h;
}

std::string json_text(std::string_view s) {
  std::string out;
  append_json_string(out, s);
  return out;
}

void print(const Heard& h, bool json) {
  if (json) {
    std::string requests, said;
    for (const Heard::Asked& a : h.requests) {
      std::string phrases;
      for (const Heard::Phrase& p : a.phrases) {
        std::string to;
        for (const std::string& id : p.refers_to) to += (to.empty() ? "" : ",") + json_text(id);
        phrases += std::string(phrases.empty() ? "" : ",") + "{\"text\":" + json_text(p.text) +
                   ",\"refers_to\":[" + to + "]}";
      }
      requests += std::string(requests.empty() ? "" : ",") +
                  "{\"fragment\":" + json_text(a.fragment) + ",\"phrases\":[" + phrases +
                  "],\"place\":" + json_text(a.place) + "}";
    }
    for (const std::string& s : h.said) said += (said.empty() ? "" : ",") + json_text(s);
    std::printf(
        "{\"utterance\":%s,\"parsed\":%s,\"understood\":%s,\"tree\":%s,\"requests\":[%s],"
        "\"said\":[%s]}\n",
        json_text(h.utterance).c_str(), h.parsed ? "true" : "false",
        h.understood() ? "true" : "false", json_text(h.tree).c_str(), requests.c_str(),
        said.c_str());
    return;
  }
  std::printf("\"%s\"\n", h.utterance.c_str());
  if (h.parsed) std::printf("  parse:   %s\n", h.tree.c_str());
  for (const Heard::Asked& a : h.requests) {
    std::string phrases;
    for (const Heard::Phrase& p : a.phrases) {
      std::string to;
      for (const std::string& id : p.refers_to) to += (to.empty() ? "" : " ") + id;
      phrases += (phrases.empty() ? "" : ", ") + p.text + " → " + (to.empty() ? "(none seen)" : to);
    }
    std::printf("  request: %s%s: %s\n", a.fragment.c_str(),
                a.place.empty() ? "" : (" " + a.place).c_str(), phrases.c_str());
  }
  for (const std::string& s : h.said) std::printf("  says:    %s\n", s.c_str());
}

// Every corpus item's utterances, each item on a fresh robot with its board.
int understand_items(const std::string& file, std::uint32_t seed, bool json,
                     const hal::RobotModel& model,
                     const std::shared_ptr<const behaviors::TriskModels>& models) {
  const std::vector<sim::TokenTestItem> items = sim::load_corpus_items(file);
  std::map<std::string, std::pair<int, int>> by_kind;  // understood, heard
  bool every = true;
  for (const sim::TokenTestItem& item : items) {
    const sim::Scenario s = sim::token_test_scenario(item, file, seed);
    Listener l(model, models, sim::scene_objects(s, seed));
    for (const sim::Event& e : s.events) {
      if (e.kind != sim::Event::Kind::Say) continue;
      const Heard h = hear(l, e.text);
      auto& [understood, heard] = by_kind[item.part];
      ++heard;
      // An utterance of the kind `unknown` is understood when the robot says what it lacks.
      const bool ok = item.part == "unknown" ? !h.said.empty() : h.understood();
      understood += ok;
      every = every && ok;
      if (json) {
        print(h, true);
      } else if (!ok) {
        std::printf("%s:%d (%s) not understood:\n", file.c_str(), item.line, item.part.c_str());
        print(h, false);
      }
    }
  }
  int understood = 0, heard = 0;
  for (const auto& [kind, n] : by_kind) {
    if (!json) std::printf("%-10s %d / %d\n", kind.c_str(), n.first, n.second);
    understood += n.first;
    heard += n.second;
  }
  if (!json) std::printf("%-10s %d / %d understood\n", "all", understood, heard);
  return every ? 0 : 1;
}

}  // namespace

int understand(std::span<const std::string_view> args) {
  std::vector<std::string> texts;
  std::string scene, board = "large", items;
  std::optional<std::uint32_t> seed;
  bool json = false;
  Args command("understand", kUsage);
  CLI::App& app = command.app();
  app.add_option("text", texts);
  app.add_option("--scene", scene);
  app.add_option("--board", board)->check(CLI::IsMember({"large", "all"}));
  app.add_option("--seed", seed)->check(at_least(0));
  app.add_option("--items", items);
  app.add_flag("--json", json);
  if (const std::optional<int> status = command.parse(args)) return *status;
  if (texts.empty() == items.empty()) return command.refuse("give utterances or --items, one");
  try {
    const std::string data = behaviors_dir();
    const hal::RobotModel model = hal::RobotModel::load(model_path());
    const auto models = behaviors::TriskModels::load(data);
    if (!items.empty()) return understand_items(items, seed.value_or(1), json, model, models);
    std::vector<sim::ObjectSpec> objects;
    if (!scene.empty()) {
      const sim::Scenario s = sim::load_scenario(scene);
      objects = sim::scene_objects(s, seed.value_or(s.seed));
    } else {
      sim::BoardSpec spec;
      spec.tokens = board == "all" ? sim::BoardSpec::Tokens::All : sim::BoardSpec::Tokens::Large;
      objects = sim::lay_out_board(spec, seed.value_or(1));
    }
    Listener l(model, models, objects);
    bool every = true;
    for (const std::string& text : texts) {
      const Heard h = hear(l, text);
      every = every && h.understood();
      print(h, json);
    }
    return every ? 0 : 1;
  } catch (const sim::ScenarioError& e) {
    std::fprintf(stderr, "osm understand: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "osm understand: %s\n", e.what());
    return 2;
  }
}

}  // namespace osm::cli
