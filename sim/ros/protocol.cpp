// The scenario harness's messages — see protocol.hpp.
#include "sim/ros/protocol.hpp"

#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "hal/ros/topics.hpp"

namespace osm::sim::ros {
namespace {

using hal::ros::RosError;

std::string number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string point(const Eigen::Vector3d& p) {
  return number(p.x()) + " " + number(p.y()) + " " + number(p.z());
}

// The first word of `line`, and the rest after one space.
std::pair<std::string, std::string> split(const std::string& line) {
  const auto space = line.find(' ');
  if (space == std::string::npos) return {line, {}};
  return {line.substr(0, space), line.substr(space + 1)};
}

// "X Y Z REST" → the point, and REST.
Eigen::Vector3d read_point(const std::string& text, std::string* rest = nullptr) {
  std::istringstream in(text);
  Eigen::Vector3d p;
  std::string x, y, z;
  if (!(in >> x >> y >> z)) throw RosError("scenario world: not a point: '" + text + "'");
  p = {std::strtod(x.c_str(), nullptr), std::strtod(y.c_str(), nullptr),
       std::strtod(z.c_str(), nullptr)};
  if (rest != nullptr) {
    std::getline(in >> std::ws, *rest);
  }
  return p;
}

std::string one_line(std::string text) {
  for (char& c : text) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return text;
}

}  // namespace

std::string begin_message(const std::string& file, std::uint32_t seed) {
  return "begin " + std::to_string(seed) + " " + file;
}

std::string tick_message(Tick tick, const std::vector<Fired>& fired) {
  std::string m = "tick " + std::to_string(tick) + "\n";
  for (const Fired& f : fired) {
    m += f.heard.empty() ? "event " + std::to_string(f.event) + "\n"
                         : "hear " + std::to_string(f.event) + " " + one_line(f.heard) + "\n";
  }
  return m;
}

std::string end_message() { return "end"; }

Control read_control(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  const auto [word, rest] = split(line);
  Control c;
  if (word == "begin") {
    const auto [seed, file] = split(rest);
    c.kind = Control::Kind::Begin;
    c.seed = static_cast<std::uint32_t>(std::strtoul(seed.c_str(), nullptr, 10));
    c.file = file;
    if (file.empty()) throw RosError("scenario control: 'begin' without a file");
    return c;
  }
  if (word == "end") return c;
  if (word != "tick") throw RosError("scenario control: not a message: '" + line + "'");
  c.kind = Control::Kind::Tick;
  c.tick = std::strtoll(rest.c_str(), nullptr, 10);
  while (std::getline(in, line)) {
    const auto [kind, what] = split(line);
    const auto [index, heard] = split(what);
    if (kind != "event" && kind != "hear") {
      throw RosError("scenario control: not an event: '" + line + "'");
    }
    c.fired.push_back({static_cast<std::size_t>(std::strtoull(index.c_str(), nullptr, 10)),
                       kind == "hear" ? heard : ""});
  }
  return c;
}

std::string world_message(Tick tick, const GroundTruth& truth, std::size_t said_before) {
  char hash[24];
  std::snprintf(hash, sizeof hash, "%016" PRIx64, truth.physics);
  std::string m =
      "world " + std::to_string(tick) + "\nphysics " + hash + "\ntool " + point(truth.tool) + "\n";
  for (const GroundTruth::Object& o : truth.objects)
    m += "object " + point(o.at) + " " + number(o.yaw) + " " + number(o.bottom) + " " + o.id + "\n";
  for (const std::string& id : truth.hand_contacts) m += "contact " + id + "\n";
  for (std::size_t i = said_before; i < truth.spoken.size(); ++i) {
    m += "said " + one_line(truth.spoken[i]) + "\n";
  }
  return m;
}

std::string error_message(const std::string& what) { return "error " + one_line(what); }

void read_world(const std::string& text, Tick tick, GroundTruth& truth) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  const auto [word, rest] = split(line);
  if (word == "error") throw RosError("the simulator node: " + rest);
  if (word != "world" || std::strtoll(rest.c_str(), nullptr, 10) != tick) {
    throw RosError("scenario world: expected the world before tick " + std::to_string(tick) +
                   ", not '" + line + "'");
  }
  truth.objects.clear();
  truth.hand_contacts.clear();
  while (std::getline(in, line)) {
    const auto [kind, what] = split(line);
    if (kind == "physics") {
      truth.physics = std::strtoull(what.c_str(), nullptr, 16);
    } else if (kind == "tool") {
      truth.tool = read_point(what);
    } else if (kind == "object") {
      GroundTruth::Object o;
      std::string rest;
      o.at = read_point(what, &rest);
      std::istringstream more(rest);
      std::string yaw, bottom;
      if (!(more >> yaw >> bottom)) throw RosError("scenario world: not an object: '" + line + "'");
      o.yaw = std::strtod(yaw.c_str(), nullptr);
      o.bottom = std::strtod(bottom.c_str(), nullptr);
      std::getline(more >> std::ws, o.id);
      truth.objects.push_back(std::move(o));
    } else if (kind == "contact") {
      truth.hand_contacts.push_back(what);
    } else if (kind == "said") {
      truth.spoken.push_back(what);
    } else {
      throw RosError("scenario world: not a line of it: '" + line + "'");
    }
  }
}

}  // namespace osm::sim::ros
