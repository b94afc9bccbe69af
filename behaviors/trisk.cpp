// thesis chapter 4 — the Trisk instance; see trisk.hpp.
#include "behaviors/trisk.hpp"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <stdexcept>
#include <string_view>

#include "behaviors/class_names.hpp"
#include "behaviors/history_fields.hpp"
#include "engine/language/grammar.hpp"
#include "hal/collision_volumes.hpp"

namespace osm::behaviors {

// Every part's definitions (behaviors/meson.build's `trisk_parts`).
#define OSM_TRISK_PART(name) void define_##name(Trisk& trisk, TriskStart& start);
#include "behaviors/trisk_parts.hpp"
#undef OSM_TRISK_PART

Trisk::Trisk(Engine& e, hal::Robot r, std::shared_ptr<const TriskModels> m)
    : engine(e),
      robot(r),
      models(std::move(m)),
      config(models->config),
      actions(models->actions),
      colors(models->colors),
      shapes(models->shapes),
      parser(models->parser),
      arm_joints(hal::CollisionVolumes(r.model).joint_indices(r.arm.chain().movable_names())),
      hand_joints(hal::CollisionVolumes(r.model).joint_indices(
          std::vector<std::string>{"finger_1", "finger_2", "finger_3", "spread_1"})),
      vision_(r, colors, config) {}

void define(Trisk& trisk, BehaviorClass cls, TriskBehavior function) {
  cls.function = [t = &trisk, function](ProcessRef self) { return function(self, t); };
  trisk.engine.define(std::move(cls));
}

namespace {

// The features the grammar's readers take from a word (understanding, questions, reference);
// every other feature of a word names the history field a description word matches.
// (`skip` is the lexicon's own: a hesitation left out before parsing.)
constexpr std::array<std::string_view, 29> kGrammarFeatures = {
    "ability",  "angle",    "calls",         "cannot",    "comparative", "count",
    "default",  "definite", "demonstrative", "direction", "distance",    "end",
    "field",    "fragment", "heard",         "manner",    "metres",      "number",
    "objects",  "ordinal",  "other",         "particle",  "pile",        "rank",
    "relation", "sense",    "set",           "skip",      "value"};

// A word's features are the grammar's or name a category a reference process matches (one of
// the history fields, history_fields.hpp); a question's `field=` names a history field.
void check_features(const Lexicon& lexicon, const LexicalEntry& e) {
  for (const auto& [key, value] : e.features) {
    const std::string where =
        lexicon.file() + ":" + std::to_string(e.line) + ": " + key + "=" + value;
    const bool grammar =
        std::find(kGrammarFeatures.begin(), kGrammarFeatures.end(), key) != kGrammarFeatures.end();
    const bool category =
        std::find(kCategories.begin(), kCategories.end(), key) != kCategories.end();
    if (!grammar && !category) {
      throw LanguageError(where + ": no history field '" + key +
                          "' a description matches (behaviors/history_fields.hpp), and " +
                          "no feature the grammar reads");
    }
    if (key != "field") continue;
    const HistoryField* field = history_field(value);
    if (field == nullptr) {
      throw LanguageError(where + ": no history field '" + value +
                          "' (behaviors/history_fields.hpp)");
    }
    if (field->type != FieldType::Text) {
      throw LanguageError(where + ": the history field '" + value + "' holds a " +
                          std::string(to_string(field->type)) +
                          "; what a question asks for is a category, a text");
    }
  }
}

// The lexicon's words that name what a request asks for (a verb's `fragment=`, a weight's `set=`)
// name a defined plan fragment or condition, with at least as many slots as the objects the word
// takes; every feature is checked (check_features).
void check_lexicon(const Engine& engine, const Lexicon& lexicon) {
  for (const LexicalEntry& e : lexicon.entries()) {
    check_features(lexicon, e);
    for (const char* key : {"fragment", "set"}) {
      const std::string& name = e.feature(key);
      if (name.empty()) continue;
      const BehaviorClass* cls = engine.classes().find(name);
      const std::string where =
          lexicon.file() + ":" + std::to_string(e.line) + ": " + key + "=" + name;
      if (cls == nullptr ||
          (cls->kind != ProcessKind::PlanFragment && cls->kind != ProcessKind::Condition)) {
        throw LanguageError(where + " is neither a plan fragment nor a condition");
      }
      const std::string& objects = e.feature("objects");
      if (!objects.empty() && std::strtoul(objects.c_str(), nullptr, 10) > cls->slots.size()) {
        throw LanguageError(where + " takes " + objects + " objects; the fragment has " +
                            std::to_string(cls->slots.size()) + " slots");
      }
    }
  }
}

}  // namespace

void check_declared_classes(const BehaviorRegistry& registry, std::size_t first,
                            std::span<const std::string_view> declared, bool all_parts) {
  const std::deque<BehaviorClass>& defined = registry.all();
  for (std::size_t i = first; i < defined.size(); ++i) {
    if (std::find(declared.begin(), declared.end(), defined[i].name) == declared.end()) {
      throw LogicError("a part defines the behavior class '" + defined[i].name +
                       "', which behaviors/class_names.hpp does not declare");
    }
  }
  if (!all_parts) return;
  for (std::string_view name : declared) {
    if (registry.find(name) == nullptr) {
      throw LogicError("behaviors/class_names.hpp declares the behavior class '" +
                       std::string(name) + "', which no part defines");
    }
  }
}

void Trisk::start(Planning* planning, const std::vector<std::string>& motivations) {
  // The ids are made here only, once; ids() is const.
  if (ids_.arm_schema != kNoSchema) throw LogicError("a Trisk instance is started once");
  ids_.planning = planning;
  TriskStart start{planning, motivations};
  const std::size_t first = engine.classes().size();
#define OSM_TRISK_PART(name) define_##name(*this, start);
#include "behaviors/trisk_parts.hpp"
#undef OSM_TRISK_PART
  ids_.social = start.social;
  check_declared_classes(engine.classes(), first, kTriskClasses, planning != nullptr);
  if (planning) {
    // The names every declaration gives, checked before anything runs.
    planning->check();
    check_lexicon(engine, parser.lexicon());
  }
  // §3.3.3: a body schema per part, each kept by its coordination process.
  ids_.arm_schema = engine.create_schema(SchemaType::Body, "arm", kArmCoordination);
  engine.instantiate(kArmProjection, {ids_.arm_schema});
  ids_.hand_schema = engine.create_schema(SchemaType::Body, "hand", kHandCoordination);
  for (std::size_t f = 0; f < ids_.finger_schemas.size(); ++f) {
    ids_.finger_schemas[f] = engine.create_schema(
        SchemaType::Body, "finger_" + std::to_string(f + 1), kFingerCoordination);
  }
  ids_.neck_schema = engine.create_schema(SchemaType::Body, "neck", kNeckCoordination);
  ids_.camera_schema = engine.create_schema(SchemaType::Body, "camera", kCameraCoordination);
  engine.instantiate(kSegmentation);
  engine.instantiate(kLookAtTable, {}, config.look_at_table_priority);
  ids_.hearing = engine.instantiate(kHearing);
  if (planning) ids_.language = engine.instantiate(kLanguage);
  ids_.speaking = engine.instantiate(kSpeaking);
  // In this order: of simultaneous collisions the collision reaction takes the touch's point.
  for (const char* detector : {kTouchContact, kLocationCollision, kTorqueCollision}) {
    ids_.contact_sources.push_back(engine.instantiate(detector));
  }
  ids_.grasp_detector = engine.instantiate(kGraspDetection);
}

vision::Vision& Trisk::vision_to_write(ProcessRef writer) {
  const std::string& cls = writer.process().cls->name;
  if (cls != kSegmentation && cls != kVisualTracker) {
    throw PermissionError(
        "only segmentation and the visual trackers write the segmentation "
        "module, not " +
        cls);
  }
  return vision_;
}

Trisk::Grasp& Trisk::grasp_to_write(ProcessRef writer) {
  if (writer.id() != ids_.grasp_detector) {
    throw PermissionError("only the grasp detector writes the grasp, not " +
                          writer.process().cls->name);
  }
  return grasp_;
}

std::shared_ptr<const TriskModels> TriskModels::load(const std::string& data,
                                                     PerceptionConfig config,
                                                     ActionConfig actions) {
  Parser parser(Grammar::load(data + "/language/grammar.cfg"),
                Lexicon::load(data + "/language/lexicon.txt"));
  std::shared_ptr<const RelatedWords> related = wordnet(parser.lexicon());
  Spelling spelling(parser.lexicon());
  return std::make_shared<const TriskModels>(
      TriskModels{vision::ColorModel::load(data + "/vision/colors.train"),
                  vision::ShapeModel::load(data + "/vision/shapes.train"), std::move(parser),
                  config, actions, std::move(related), std::move(spelling)});
}

std::shared_ptr<Trisk> start_trisk(Engine& engine, hal::Robot robot,
                                   std::shared_ptr<const TriskModels> models, Planning* planning,
                                   const std::vector<std::string>& motivations) {
  auto t = std::make_shared<Trisk>(engine, robot, std::move(models));
  t->start(planning, motivations);
  engine.keep(t);  // its processes use it to the end
  return t;
}

std::shared_ptr<Trisk> start_trisk(Engine& engine, hal::Robot robot, const std::string& data,
                                   Planning* planning, const std::vector<std::string>& motivations,
                                   PerceptionConfig config) {
  return start_trisk(engine, robot, TriskModels::load(data, config), planning, motivations);
}

}  // namespace osm::behaviors
