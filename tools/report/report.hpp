// thesis Figures 1-4, 3-1 (plan hierarchies) and 4-6 (the belief context over the camera's view):
// `osm run FILE --report DIR` writes a self-contained HTML report of one run — DIR/index.html
// (no network: the page's script and styles are inline, the run's data a JSON object in it) and
// DIR/frames/*.png (written by OpenCV) and DIR/video.mp4 (every camera frame with the overlay,
// H.264: tools/report/video.hpp). It shows, on one time slider: the timeline of speech in
// and out, motivations, plan outcomes and schema changes; the plan hierarchy under each
// motivation at every change, drawn as a tree; which process held each resource over time; each
// object schema's interaction history (attributes and outcomes over time, with the process that
// wrote them; numbers sampled once a simulated second); the camera frames with the belief
// overlay (tools/report/overlay.hpp), one each second and at every timeline entry; and each
// expectation's result. Everything comes from the trace records and the belief context: the
// report sees what the robot believed, and the expectations say what was true.
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/engine.hpp"
#include "engine/trace/events.hpp"
#include "hal/camera_geometry.hpp"
#include "hal/device_interfaces.hpp"
#include "sim/scenario.hpp"
#include "sim/scenario_run.hpp"
#include "tools/report/video.hpp"

namespace osm::report {

class Report {
 public:
  // Makes DIR and DIR/frames (std::runtime_error if it cannot).
  Report(std::string dir, const sim::Scenario& scenario, std::uint32_t seed);

  void record(const Traced& event);
  // A camera frame taken at `taken`, with the belief overlay drawn (belief_overlay).
  void frame(Tick taken, const cv::Mat& overlaid);
  // Writes DIR/index.html (std::runtime_error if it cannot).
  void finish(const sim::RunReport& run);

 private:
  struct ProcessInfo {
    std::string cls, kind, bind;  // bind: the JSON array as written
    std::int64_t owner = 0, created = 0, finished = -1;
    std::string outcome;  // "ok" or the failure's reason, once finished
  };
  struct Root {
    std::string motivation;
    std::string score;
    std::int64_t from = 0, to = -1;
  };
  struct Entry {
    std::int64_t tick;
    std::string value;  // JSON as written
    std::int64_t source;
  };
  struct SchemaInfo {
    std::string type, label;
    std::int64_t created = 0, deleted = -1;
    std::map<std::string, std::vector<Entry>> fields;
    std::map<std::string, Entry> pending;  // a sampled field's newest value not yet kept
    std::vector<std::string> outcomes;     // JSON arrays [tick, class, ok, reason]
  };

  // What each kind of event adds to the report; the rest add nothing.
  void on(Tick t, const events::ProcessCreated& e);
  void on(Tick t, const events::ProcessFinished& e);
  void on(Tick t, const events::PlanSupported& e);
  void on(Tick t, const events::PlanRootEnded& e);
  void on(Tick t, const events::PlanAttached& e);
  void on(Tick t, const events::ScenarioEvent& e);
  void on(Tick t, const events::SpeechOut& e);
  void on(Tick t, const events::ResourceGranted& e);
  void on(Tick t, const events::ResourceLost& e);
  void on(Tick t, const events::ResourceReleased& e);
  void on(Tick t, const events::SchemaCreated& e);
  void on(Tick t, const events::SchemaDeleted& e);
  void on(Tick t, const events::HistoryAttribute& e);
  void on(Tick t, const events::HistoryOutcome& e);
  template <class Other>
  void on(Tick /*t*/, const Other& /*e*/) {}
  void released(Tick t, std::string_view res, ProcessId pid);
  void timeline(std::int64_t tick, const char* kind, std::string_view text);
  void snapshot(std::int64_t tick);
  void tree(std::int64_t pid, int depth, std::string& out, int& nodes) const;

  std::string dir_;
  std::string name_;
  std::uint32_t seed_;
  double duration_s_;
  std::map<std::int64_t, ProcessInfo> processes_;
  std::map<std::int64_t, std::vector<std::int64_t>> owned_;
  std::map<std::int64_t, Root> roots_;
  std::map<std::int64_t, SchemaInfo> schemas_;
  std::vector<std::string> timeline_;   // JSON arrays [tick, kind, text]
  std::vector<std::string> snapshots_;  // JSON arrays [tick, [[depth, pid, class, kind, bind]…]]
  std::vector<std::string> resources_;  // JSON arrays [resource, pid, from, to]
  std::map<std::string, std::pair<std::int64_t, std::int64_t>, std::less<>> holding_;
  std::vector<std::string> frames_;  // JSON arrays [tick, file]
  OverlayVideo video_;               // DIR/video.mp4: every frame, played in the page
  std::int64_t last_tick_ = 0, tree_changed_ = -1, last_frame_ = -1000000, last_event_ = -1;
};

// The page: HTML, styles and script, with "/*DATA*/" where the run's JSON goes.
extern const char* const kReportPage;

}  // namespace osm::report
