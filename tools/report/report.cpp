// The HTML report of a run — see report.hpp.
#include "tools/report/report.hpp"

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "engine/trace/trace.hpp"
#include "engine/trace/trace_reader.hpp"
#include "tools/report/output_file.hpp"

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
    throw std::runtime_error("cannot make the folder " + dir_ + "/frames");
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

void Report::record(std::string_view line) {
  const auto r = TraceRecord::parse(line);
  if (!r || r->tick() < 0) return;
  const std::int64_t t = r->tick();
  if (tree_changed_ >= 0 && t > tree_changed_) {
    snapshot(tree_changed_);
    tree_changed_ = -1;
  }
  last_tick_ = t;
  const std::string_view kind = r->kind();
  const auto num = [&](std::string_view key) { return r->integer(key).value_or(0); };
  const auto str = [&](std::string_view key) { return r->text(key).value_or(""); };
  if (kind == "process.created") {
    ProcessInfo& p = processes_[num("pid")];
    p.cls = str("class");
    p.kind = str("kind");
    p.bind = std::string(r->raw("bind").value_or("[]"));
    p.owner = num("owner");
    p.created = t;
    owned_[p.owner].push_back(num("pid"));
    if (in_plan(p.kind) && processes_.contains(p.owner)) tree_changed_ = t;
  } else if (kind == "process.finished") {
    const auto it = processes_.find(num("pid"));
    if (it != processes_.end()) {
      it->second.finished = t;
      it->second.outcome = r->raw("ok") == "true" ? "ok" : str("reason");
      if (in_plan(it->second.kind) || roots_.contains(it->first)) tree_changed_ = t;
    }
  } else if (kind == "plan.supported") {
    Root& root = roots_[num("pid")];
    root.motivation = str("motivation");
    root.score = std::string(r->raw("score").value_or("0"));
    root.from = t;
    const auto it = processes_.find(num("pid"));
    timeline(t, "plan",
             root.motivation + " supports " + (it != processes_.end() ? it->second.cls : "?") +
                 " (" + root.score + ")");
    tree_changed_ = t;
  } else if (kind == "plan.root_ended") {
    Root& root = roots_[num("pid")];
    root.to = t;
    timeline(t, "plan",
             root.motivation + "'s plan ended: " +
                 (r->raw("achieved") == "true" ? "achieved" : "not achieved, " + str("reason")));
    tree_changed_ = t;
  } else if (kind == "plan.attached") {
    tree_changed_ = t;
  } else if (kind == "scenario.event") {
    timeline(t, "event", str("what"));
  } else if (kind == "speech.out") {
    timeline(t, "said", str("text"));
  } else if (kind == "resource.granted") {
    holding_[str("res")] = {num("pid"), t};
  } else if (kind == "resource.lost" || kind == "resource.released") {
    const auto it = holding_.find(str("res"));
    if (it != holding_.end() && it->second.first == num("pid")) {
      resources_.push_back("[" + json_text(it->first) + "," + std::to_string(it->second.first) +
                           "," + std::to_string(it->second.second) + "," + std::to_string(t) + "]");
      holding_.erase(it);
    }
  } else if (kind == "schema.created") {
    SchemaInfo& s = schemas_[num("schema")];
    s.type = str("type");
    s.label = str("label");
    s.created = t;
    if (s.type == "object")
      timeline(t, "schema", "object schema #" + std::to_string(num("schema")));
  } else if (kind == "schema.deleted") {
    const auto it = schemas_.find(num("schema"));
    if (it != schemas_.end()) {
      it->second.deleted = t;
      if (it->second.type == "object") {
        timeline(t, "schema", "object schema #" + std::to_string(it->first) + " deleted");
      }
    }
  } else if (kind == "history.attribute" && r->raw("schema")) {
    const auto it = schemas_.find(num("schema"));
    if (it == schemas_.end() || it->second.type != "object") return;
    SchemaInfo& s = it->second;
    const std::string field = str("field");
    const std::string value(r->raw("value").value_or("null"));
    std::vector<Entry>& kept = s.fields[field];
    const bool numeric =
        !value.empty() && value.front() != '"' && value != "true" && value != "false";
    const Entry e{t, value, num("src")};
    if (!numeric) {
      if (kept.empty() || kept.back().value != value) kept.push_back(e);
    } else if (kept.empty() || t >= kept.back().tick + kSampleEvery) {
      kept.push_back(e);
      s.pending.erase(field);
    } else {
      s.pending.insert_or_assign(field, e);
    }
  } else if (kind == "history.outcome") {
    const std::string cls = str("class");
    const bool ok = r->raw("ok") == "true";
    const std::string text = "[" + std::to_string(t) + "," + json_text(cls) + "," +
                             (ok ? "true" : "false") + "," + json_text(str("reason")) + "]";
    for (std::string_view b = r->raw("bind").value_or("[]"); !b.empty();) {
      const std::size_t start = b.find_first_of("0123456789");
      if (start == std::string_view::npos) break;
      std::size_t end = start;
      while (end < b.size() && b[end] >= '0' && b[end] <= '9') ++end;
      const auto it = schemas_.find(std::stoll(std::string(b.substr(start, end - start))));
      if (it != schemas_.end() && it->second.type == "object") it->second.outcomes.push_back(text);
      b.remove_prefix(end);
    }
    const auto p = processes_.find(num("pid"));
    if (p != processes_.end() && p->second.kind == "plan_fragment") {
      timeline(t, ok ? "outcome" : "failure",
               cls + (ok ? " succeeded" : " failed: " + str("reason")));
    }
  }
}

void Report::frame(Tick taken, const cv::Mat& overlaid) {
  video_.write(overlaid);
  if (taken < last_frame_ + kFrameEvery && last_event_ <= last_frame_) return;
  last_frame_ = taken;
  char name[40];
  std::snprintf(name, sizeof name, "frames/frame-%06lld.png", static_cast<long long>(taken));
  if (!cv::imwrite(dir_ + "/" + name, overlaid)) {
    throw std::runtime_error("cannot write " + dir_ + "/" + name);
  }
  frames_.push_back("[" + std::to_string(taken) + "," + json_text(name) + "]");
}

void Report::finish(const sim::RunReport& run) {
  video_.close();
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
