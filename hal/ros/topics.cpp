// The ROS topics' names — see topics.hpp.
#include "hal/ros/topics.hpp"

#include <yaml-cpp/yaml.h>

namespace osm::hal::ros {
namespace {

class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  // The name at `field` (dotted, from `node`, which is at `prefix`), a non-empty scalar.
  std::string name(const YAML::Node& node, const std::string& field,
                   const std::string& prefix = "") {
    YAML::Node at = node, key_node = node;
    std::string::size_type from = 0;
    for (;;) {
      const auto dot = field.find('.', from);
      const std::string key = field.substr(from, dot - from);
      if (!at.IsMap() || !at[key]) fail(at, prefix + field, "missing");
      for (const auto& kv : at) {
        if (kv.first.Scalar() == key) key_node.reset(kv.first);
      }
      at.reset(at[key]);  // (operator= would change the node, not move to it)
      if (dot == std::string::npos) break;
      from = dot + 1;
    }
    // (An empty value's own place is where the next line begins: name the key's.)
    if (!at.IsScalar() || at.Scalar().empty()) fail(key_node, prefix + field, "not a name");
    return at.Scalar();
  }
  [[noreturn]] void fail(const YAML::Node& at, const std::string& field, const char* what) {
    const int line = at.Mark().line >= 0 ? at.Mark().line + 1 : 1;
    throw RosError(path_ + ":" + std::to_string(line) + ": field '" + field + "': " + what);
  }

 private:
  std::string path_;
};

}  // namespace

RosTopics load_topics(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw RosError(path + ": cannot read the ROS topics file");
  } catch (const YAML::Exception& e) {
    throw RosError(path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  Reader r(path);
  RosTopics t;
  t.frame = r.name(root, "frame");
  for (auto [device, topics] : {std::pair{"arm", &t.arm}, {"hand", &t.hand}, {"neck", &t.neck}}) {
    topics->state = r.name(root, std::string(device) + ".state");
    topics->command = r.name(root, std::string(device) + ".command");
  }
  t.image = r.name(root, "camera.image");
  t.camera_info = r.name(root, "camera.info");
  const YAML::Node tips = root["fingertips"];
  if (!tips.IsSequence() || tips.size() != 3) {
    r.fail(tips ? tips : root, "fingertips", "needs a list of three {wrench, contact}");
  }
  for (std::size_t i = 0; i < 3; ++i) {
    const std::string field = "fingertips." + std::to_string(i + 1);
    if (!tips[i].IsMap()) r.fail(tips[i], field, "needs {wrench, contact}");
    t.fingertips[i].wrench = r.name(tips[i], "wrench", field + ".");
    t.fingertips[i].contact = r.name(tips[i], "contact", field + ".");
  }
  t.heard = r.name(root, "speech.heard");
  t.said = r.name(root, "speech.said");
  t.sensed = r.name(root, "lockstep.sensed");
  t.commanded = r.name(root, "lockstep.commanded");
  t.control = r.name(root, "scenario.control");
  t.world = r.name(root, "scenario.world");
  return t;
}

}  // namespace osm::hal::ros
