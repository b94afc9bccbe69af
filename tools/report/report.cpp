// The HTML report of a run — see report.hpp.
#include "tools/report/report.hpp"

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <span>
#include <stdexcept>
#include <variant>

#include "engine/base/errors.hpp"
#include "engine/base/output_file.hpp"
#include "engine/trace/trace.hpp"

namespace osm::report {
namespace {

constexpr std::int64_t kFrameEvery = 100;   // ticks between report frames (a second)
constexpr std::int64_t kSampleEvery = 100;  // ticks between kept values of a numeric field

// Kinds of process drawn in the plan hierarchy below a motivation's root.
bool in_plan(std::string_view kind) {
  return kind == "plan_fragment" || kind == "condition" || kind == "action" || kind == "sensory" ||
         kind == "reaction_control";
}

std::string json_text(std::string_view text) {
  std::string out;
  append_json_string(out, text);
  return out;
}

// Ids as a JSON array.
std::string json_ids(std::span<const SchemaId> ids) {
  std::string out = "[";
  for (std::size_t i = 0; i < ids.size(); ++i) out += (i ? "," : "") + std::to_string(ids[i]);
  return out + "]";
}

std::string joined(const std::vector<std::string>& items) {
  std::string out = "[";
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += ",\n";
    out += items[i];
  }
  return out + "]";
}

}  // namespace

Report::Report(std::string dir, const sim::Scenario& scenario, std::uint32_t seed)
    : dir_(std::move(dir)),
      name_(scenario.name),
      seed_(seed),
      duration_s_(scenario.duration_s),
      video_(dir_ + "/video.mp4", scenario.camera_rate_hz) {
  std::error_code ec;
  std::filesystem::create_directories(dir_ + "/frames", ec);
  if (ec || !std::filesystem::is_directory(dir_ + "/frames")) {
    throw RuntimeError("cannot make the folder " + dir_ + "/frames");
  }
}

void Report::timeline(std::int64_t tick, const char* kind, std::string_view text) {
  timeline_.push_back("[" + std::to_string(tick) + "," + json_text(kind) + "," + json_text(text) +
                      "]");
  last_event_ = tick;
}

void Report::tree(std::int64_t pid, int depth, std::string& out, int& nodes) const {
  const auto it = processes_.find(pid);
  if (it == processes_.end() || it->second.finished >= 0) return;
  const ProcessInfo& p = it->second;
  if (nodes > 0) out += ",";
  out += "[" + std::to_string(depth) + "," + std::to_string(pid) + "," + json_text(p.cls) + "," +
         json_text(p.kind) + "," + (p.bind.empty() ? "[]" : p.bind) + "]";
  ++nodes;
  if (const auto o = owned_.find(pid); o != owned_.end()) {
    for (std::int64_t child : o->second) {
      const auto c = processes_.find(child);
      if (c != processes_.end() && in_plan(c->second.kind)) tree(child, depth + 1, out, nodes);
    }
  }
}

void Report::snapshot(std::int64_t tick) {
  std::string nodes;
  int n = 0;
  for (const auto& [pid, root] : roots_) {
    if (root.to >= 0) continue;
    tree(pid, 0, nodes, n);
  }
  snapshots_.push_back("[" + std::to_string(tick) + ",[" + nodes + "]]");
}

void Report::record(const Traced& e) {
  const std::int64_t t = e.tick;
  if (tree_changed_ >= 0 && t > tree_changed_) {
    snapshot(tree_changed_);
    tree_changed_ = -1;
  }
  last_tick_ = t;
  std::visit([&](const auto& ev) { on(t, ev); }, e.event);
}

void Report::on(Tick t, const events::ProcessCreated& e) {
  ProcessInfo& p = processes_[e.pid];
  p.cls = e.cls;
  p.kind = e.process_kind;
  p.bind = json_ids(e.bind);
  p.owner = e.owner;
  p.created = t;
  owned_[p.owner].push_back(e.pid);
  if (in_plan(p.kind) && processes_.contains(p.owner)) tree_changed_ = t;
}

void Report::on(Tick t, const events::ProcessFinished& e) {
  const auto it = processes_.find(e.pid);
  if (it == processes_.end()) return;
  it->second.finished = t;
  it->second.outcome = e.ok ? "ok" : std::string(e.reason);
  if (in_plan(it->second.kind) || roots_.contains(it->first)) tree_changed_ = t;
}

void Report::on(Tick t, const events::PlanSupported& e) {
  Root& root = roots_[e.pid];
  root.motivation = e.motivation;
  root.score.clear();
  append_json_value(root.score, e.score);
  root.from = t;
  const auto it = processes_.find(e.pid);
  timeline(t, "plan",
           root.motivation + " supports " + (it != processes_.end() ? it->second.cls : "?") + " (" +
               root.score + ")");
  tree_changed_ = t;
}

void Report::on(Tick t, const events::PlanRootEnded& e) {
  Root& root = roots_[e.pid];
  root.to = t;
  timeline(t, "plan",
           root.motivation + "'s plan ended: " +
               (e.achieved ? "achieved" : "not achieved, " + std::string(e.reason)));
  tree_changed_ = t;
}

void Report::on(Tick t, const events::PlanAttached& /*e*/) { tree_changed_ = t; }

void Report::on(Tick t, const events::ScenarioEvent& e) { timeline(t, "event", e.what); }

void Report::on(Tick t, const events::SpeechOut& e) { timeline(t, "said", e.text); }

void Report::on(Tick t, const events::ResourceGranted& e) {
  holding_[std::string(e.res)] = {e.pid, t};
}

void Report::on(Tick t, const events::ResourceLost& e) { released(t, e.res, e.pid); }

void Report::on(Tick t, const events::ResourceReleased& e) { released(t, e.res, e.pid); }

void Report::released(Tick t, std::string_view res, ProcessId pid) {
  const auto it = holding_.find(res);
  if (it == holding_.end() || it->second.first != pid) return;
  resources_.push_back("[" + json_text(it->first) + "," + std::to_string(it->second.first) + "," +
                       std::to_string(it->second.second) + "," + std::to_string(t) + "]");
  holding_.erase(it);
}

void Report::on(Tick t, const events::SchemaCreated& e) {
  SchemaInfo& s = schemas_[e.schema];
  s.type = e.type;
  s.label = e.label;
  s.created = t;
  if (s.type == "object") timeline(t, "schema", "object schema #" + std::to_string(e.schema));
}

void Report::on(Tick t, const events::SchemaDeleted& e) {
  const auto it = schemas_.find(e.schema);
  if (it == schemas_.end()) return;
  it->second.deleted = t;
  if (it->second.type == "object") {
    timeline(t, "schema", "object schema #" + std::to_string(it->first) + " deleted");
  }
}

void Report::on(Tick t, const events::HistoryAttribute& e) {
  const auto it = schemas_.find(e.schema);
  if (e.schema == kNoSchema || it == schemas_.end() || it->second.type != "object") return;
  SchemaInfo& s = it->second;
  const std::string field(e.field);
  std::string value;
  append_json_value(value, *e.value);
  std::vector<Entry>& kept = s.fields[field];
  const bool numeric =
      !std::holds_alternative<std::string>(*e.value) && !std::holds_alternative<bool>(*e.value);
  const Entry entry{t, value, e.src};
  if (!numeric) {
    if (kept.empty() || kept.back().value != value) kept.push_back(entry);
  } else if (kept.empty() || t >= kept.back().tick + kSampleEvery) {
    kept.push_back(entry);
    s.pending.erase(field);
  } else {
    s.pending.insert_or_assign(field, entry);
  }
}

void Report::on(Tick t, const events::HistoryOutcome& e) {
  const std::string cls(e.cls);
  const std::string reason = e.ok ? "" : std::string(e.reason);
  const std::string text = "[" + std::to_string(t) + "," + json_text(cls) + "," +
                           (e.ok ? "true" : "false") + "," + json_text(reason) + "]";
  for (SchemaId b : e.bind) {
    const auto it = schemas_.find(b);
    if (it != schemas_.end() && it->second.type == "object") it->second.outcomes.push_back(text);
  }
  const auto p = processes_.find(e.pid);
  if (p != processes_.end() && p->second.kind == "plan_fragment") {
    timeline(t, e.ok ? "outcome" : "failure", cls + (e.ok ? " succeeded" : " failed: " + reason));
  }
}

void Report::frame(Tick taken, const cv::Mat& overlaid) {
  video_.write(overlaid);
  if (taken < last_frame_ + kFrameEvery && last_event_ <= last_frame_) return;
  last_frame_ = taken;
  char name[40];
  std::snprintf(name, sizeof name, "frames/frame-%06lld.png", static_cast<long long>(taken));
  if (!cv::imwrite(dir_ + "/" + name, overlaid)) {
    throw RuntimeError("cannot write " + dir_ + "/" + name);
  }
  frames_.push_back("[" + std::to_string(taken) + "," + json_text(name) + "]");
}

void Report::finish(const sim::RunReport& run) {
  video_.finish();
  if (tree_changed_ >= 0) snapshot(tree_changed_);
  for (const auto& [res, held] : holding_) {
    resources_.push_back("[" + json_text(res) + "," + std::to_string(held.first) + "," +
                         std::to_string(held.second) + "," + std::to_string(last_tick_) + "]");
  }
  std::string processes = "{";
  for (const auto& [pid, p] : processes_) {
    if (processes.size() > 1) processes += ",";
    processes += "\"" + std::to_string(pid) + "\":[" + json_text(p.cls) + "," + json_text(p.kind) +
                 "," + std::to_string(p.created) + "," + std::to_string(p.finished) + "," +
                 json_text(p.outcome) + "]";
  }
  processes += "}";
  std::vector<std::string> roots;
  for (const auto& [pid, root] : roots_) {
    roots.push_back("[" + std::to_string(pid) + "," + json_text(root.motivation) + "," +
                    root.score + "," + std::to_string(root.from) + "," + std::to_string(root.to) +
                    "]");
  }
  std::vector<std::string> schemas;
  for (auto& [id, s] : schemas_) {
    if (s.type != "object") continue;
    for (const auto& [field, e] : s.pending) s.fields[field].push_back(e);
    std::string fields = "{";
    for (const auto& [field, entries] : s.fields) {
      if (fields.size() > 1) fields += ",";
      fields += json_text(field) + ":[";
      for (std::size_t i = 0; i < entries.size(); ++i) {
        if (i > 0) fields += ",";
        fields += "[" + std::to_string(entries[i].tick) + "," + entries[i].value + "," +
                  std::to_string(entries[i].source) + "]";
      }
      fields += "]";
    }
    fields += "}";
    schemas.push_back("[" + std::to_string(id) + "," + json_text(s.label) + "," +
                      std::to_string(s.created) + "," + std::to_string(s.deleted) + "," + fields +
                      "," + joined(s.outcomes) + "]");
  }
  std::vector<std::string> expectations;
  for (const sim::ExpectationResult& x : run.results) {
    expectations.push_back("[" + std::to_string(x.expectation->line) + "," +
                           json_text(x.expectation->text) + "," + (x.met ? "true" : "false") + "," +
                           json_text(x.observed) + "]");
  }
  const std::string data =
      "{\"name\":" + json_text(name_) + ",\"seed\":" + std::to_string(seed_) +
      ",\"duration\":" + std::to_string(duration_s_) + ",\"end\":" + std::to_string(last_tick_) +
      ",\"hash\":" + json_text(hex64(run.trace_hash)) +
      ",\"video\":" + (video_.frames() > 0 ? "\"video.mp4\"" : "null") +
      ",\n\"timeline\":" + joined(timeline_) + ",\n\"snapshots\":" + joined(snapshots_) +
      ",\n\"roots\":" + joined(roots) + ",\n\"resources\":" + joined(resources_) +
      ",\n\"processes\":" + processes + ",\n\"schemas\":" + joined(schemas) +
      ",\n\"frames\":" + joined(frames_) + ",\n\"expectations\":" + joined(expectations) + "}";
  std::string safe;  // no "</script>" inside the script: "<\/" is the same JSON
  for (std::size_t i = 0; i < data.size(); ++i) {
    safe += data[i];
    if (data[i] == '<' && i + 1 < data.size() && data[i + 1] == '/') safe += '\\';
  }
  std::string page = kReportPage;
  const std::size_t at = page.find("/*DATA*/");
  page.replace(at, 8, safe);
  write_whole(dir_ + "/index.html", page);
}

}  // namespace osm::report
