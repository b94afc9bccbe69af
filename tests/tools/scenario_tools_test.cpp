// The tools for people who run scenarios — `osm replay` passes for its own trace and
// finds the first divergence of an altered one; `osm golden` passes for the committed digests
// and fails for a changed run; `osm run DIR` runs a folder in parallel with a summary table and
// JUnit XML; `--video` writes an MPEG-4 file; and the HTML report, opened in headless Chromium,
// shows a timeline, a plan tree and a frame with its overlay.
#include <gtest/gtest.h>

#include <signal.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <string>
#include <thread>

#include "osm_process.hpp"

namespace {

using osm_tools_test::osm;
using osm_tools_test::Result;
using osm_tools_test::slurp;
using osm_tools_test::write_temp;

const std::string kScenarios = std::string(OSM_SOURCE_DIR) + "/scenarios";

std::string fresh_dir(const std::string& name) {
  const std::string dir = ::testing::TempDir() + name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(Replay, ATraceReplaysToTheSameRecords) {
  const std::string trace = ::testing::TempDir() + "osm_replay.trace";
  ASSERT_EQ(
      osm("run --quiet --trace " + trace + " " + kScenarios + "/checks/push-block.yaml").status, 0);
  const std::string text = slurp(trace);
  ASSERT_TRUE(text.starts_with("{\"trace\":\"osm\",\"scenario\":")) << text.substr(0, 200);
  Result r = osm("replay " + trace);
  EXPECT_EQ(r.status, 0) << r.out;
  // Every record of the trace: its lines but the header.
  const auto records = std::count(text.begin(), text.end(), '\n') - 1;
  EXPECT_NE(r.out.find("the same " + std::to_string(records) + " records"), std::string::npos)
      << r.out;
}

// A trace moved with its scenario to another folder replays: the header's path no longer
// resolves, and the scenario is found beside the trace.
TEST(Replay, ATraceMovedWithItsScenarioFindsItBesideIt) {
  const std::string made = fresh_dir("osm_replay_made"), moved = fresh_dir("osm_replay_moved");
  std::filesystem::copy_file(kScenarios + "/checks/push-block.yaml", made + "/push-block.yaml");
  ASSERT_EQ(osm("run --quiet --trace " + made + "/run.trace " + made + "/push-block.yaml").status,
            0);
  for (const char* f : {"/run.trace", "/push-block.yaml"}) {
    std::filesystem::rename(made + f, moved + f);
  }
  const Result r = osm("replay " + moved + "/run.trace");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("the same "), std::string::npos) << r.out;
}

TEST(Replay, AnAlteredTraceDivergesAtTheRecordThatWasChanged) {
  const std::string trace = ::testing::TempDir() + "osm_replay_altered.trace";
  ASSERT_EQ(
      osm("run --quiet --trace " + trace + " " + kScenarios + "/checks/push-block.yaml").status, 0);
  // Change record 400 (line 401, after the header): its tick stays, a value changes.
  std::string text = slurp(trace);
  std::size_t at = 0;
  for (int line = 0; line < 400; ++line) at = text.find('\n', at) + 1;
  const std::size_t end = text.find('\n', at);
  const std::string original = text.substr(at, end - at);
  const std::size_t tick_end = original.find(',');
  const std::string tick = original.substr(5, tick_end - 5);  // {"t":TICK,
  const std::string altered = original.substr(0, original.size() - 1) + ",\"x\":1}";
  text.replace(at, end - at, altered);
  const std::string bad = write_temp("osm_replay_bad.trace", text);
  Result r = osm("replay " + bad);
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("diverges at record 400 (tick " + tick + ","), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  recorded: " + altered + "\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  replayed: " + original + "\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("the 5 records before it"), std::string::npos) << r.out;
  // A trace with no header, and a scenario changed since, are bad input.
  EXPECT_EQ(osm("replay " + write_temp("osm_noheader.trace", original + "\n")).status, 2);
}

TEST(Golden, TheCommittedDigestMatchesAndAChangedRunDoesNot) {
  Result same = osm("golden check " + kScenarios + "/checks/push-block.yaml");
  EXPECT_EQ(same.status, 0) << same.out;
  EXPECT_NE(same.out.find("1 scenarios, 0 changed"), std::string::npos) << same.out;

  const std::string dir = fresh_dir("osm_golden");
  const std::string scenario = dir + "/push.yaml";
  std::string text = slurp(kScenarios + "/checks/push-block.yaml");
  write_temp("osm_golden/push.yaml", text);
  ASSERT_EQ(osm("golden update " + scenario + " --dir " + dir + "/g").status, 0);
  ASSERT_TRUE(std::filesystem::exists(dir + "/g/push.golden"));
  EXPECT_EQ(osm("golden check " + scenario + " --dir " + dir + "/g").status, 0);
  // The push comes harder: the trace is another one from the push on.
  const std::size_t v = text.find("velocity: [");
  ASSERT_NE(v, std::string::npos) << text;
  text.insert(v + 11, "1");
  write_temp("osm_golden/push.yaml", text);
  Result changed = osm("golden check " + scenario + " --dir " + dir + "/g");
  EXPECT_EQ(changed.status, 1) << changed.out;
  EXPECT_NE(changed.out.find("CHANGED"), std::string::npos) << changed.out;
  EXPECT_NE(changed.out.find("first differs between"), std::string::npos) << changed.out;
  Result updated = osm("golden update " + scenario + " --dir " + dir + "/g");
  EXPECT_EQ(updated.status, 0) << updated.out;
  EXPECT_NE(updated.out.find("trace hash "), std::string::npos) << updated.out;
  EXPECT_EQ(osm("golden check " + scenario + " --dir " + dir + "/g").status, 0);
}

TEST(Batch, AFolderRunsInParallelWithASummaryAndJUnit) {
  const std::string dir = fresh_dir("osm_batch");
  std::filesystem::create_directories(dir + "/more");
  std::filesystem::copy_file(kScenarios + "/checks/push-block.yaml", dir + "/push.yaml");
  write_temp("osm_batch/more/failing.yaml",
             "duration: 0.5\nscene:\n  objects:\n    - {id: a, shape: sphere, radius: 0.03, at: "
             "[0.4, 0]}\nexpect:\n  - {moved: a, min: 0.2}\n");
  const std::string junit = dir + "/results.xml";
  Result r = osm("run " + dir + " --jobs 2 --junit " + junit);
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("scenario"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("more/failing.yaml"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("2 scenarios: 1 passed, 1 failed, 0 could not run"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("[========================] 2/2"), std::string::npos) << r.out;
  const std::string xml = slurp(junit);
  EXPECT_NE(xml.find("<testsuites name=\"osm\" tests=\"2\" failures=\"1\" errors=\"0\""),
            std::string::npos)
      << xml;
  EXPECT_NE(xml.find("<testcase classname=\"more\" name=\"failing.yaml\""), std::string::npos)
      << xml;
  // A file directly in the folder is of the folder; the suite says when it ran.
  EXPECT_NE(xml.find("<testcase classname=\"osm_batch\" name=\"push.yaml\""), std::string::npos)
      << xml;
  EXPECT_NE(xml.find("\" timestamp=\"20"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<failure type=\"expectations not met\" message=\"0 of 1 expectations met"),
            std::string::npos)
      << xml;
  // Each run's narrative is its output.
  const std::size_t out = xml.find("<system-out>", xml.find("name=\"failing.yaml\""));
  ASSERT_NE(out, std::string::npos) << xml;
  const std::string narrative = xml.substr(out, xml.find("</system-out>", out) - out);
  EXPECT_NE(narrative.find("FAILED"), std::string::npos) << xml;
  EXPECT_EQ(osm("run " + dir + " --jobs 0").status, 2);
  EXPECT_EQ(osm("run " + fresh_dir("osm_batch_empty")).status, 2);
}

// The pid of a process whose command line holds `part`, or 0.
pid_t process_with(const std::string& part) {
  for (const auto& e : std::filesystem::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string cmdline = slurp(e.path().string() + "/cmdline");
    std::replace(cmdline.begin(), cmdline.end(), '\0', ' ');
    if (cmdline.find(part) != std::string::npos) return static_cast<pid_t>(std::stoi(name));
  }
  return 0;
}

// A run that a signal ends is named by its signal in the summary, the table and the JUnit file.
TEST(Batch, ARunEndedByASignalIsNamedByIt) {
  const std::string dir = fresh_dir("osm_batch_signal");
  write_temp("osm_batch_signal/long.yaml", "duration: 3000\nscene:\n  objects: []\n");
  const std::string junit = dir + "/results.xml";
  Result r;
  std::thread batch([&] { r = osm("run " + dir + " --junit " + junit); });
  const std::string child = dir + "/long.yaml --progress";  // the run's own process
  pid_t pid = 0;
  for (int i = 0; i < 600 && (pid = process_with(child)) == 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));  // until it runs, ≤ 60 s
  }
  if (pid != 0) ::kill(pid, SIGSEGV);
  batch.join();
  ASSERT_NE(pid, 0) << "the batch never started its run: " << r.out;
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("long.yaml  SIGSEGV"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ended by SIGSEGV (Segmentation fault)"), std::string::npos) << r.out;
  EXPECT_NE(slurp(junit).find("<error type=\"SIGSEGV\" message=\"ended by SIGSEGV"),
            std::string::npos)
      << slurp(junit);
}

// H.264 in MP4 (an "avc1" sample entry with its "avcC" configuration), which browsers play; not
// MPEG-4 part 2 ("mp4v"), which Chromium refuses.
TEST(Video, TheOverlaidViewIsWrittenAsH264) {
  const std::string out = ::testing::TempDir() + "osm_video.mp4";
  std::filesystem::remove(out);
  ASSERT_EQ(osm("run --quiet --video " + out + " " + kScenarios + "/checks/push-block.yaml").status,
            0);
  const std::string mp4 = slurp(out);
  ASSERT_GT(mp4.size(), 10000u);
  EXPECT_EQ(mp4.substr(4, 4), "ftyp");  // an ISO base media file
  EXPECT_NE(mp4.find("avcC"), std::string::npos);
  EXPECT_EQ(mp4.find("mp4v"), std::string::npos);
}

// The report in a real browser: Chromium runs the page's script from disk (no network) and the
// page says what it drew.
TEST(Report, HeadlessChromiumShowsTheTimelineAPlanTreeAndAnOverlaidFrame) {
  const std::string dir = fresh_dir("osm_report");
  Result run = osm("run --quiet --report " + dir + " " + kScenarios + "/token_test/part1_01.yaml");
  ASSERT_EQ(run.status, 0) << run.out;
  ASSERT_TRUE(std::filesystem::exists(dir + "/index.html"));
  const std::string profile = fresh_dir("osm_report_profile");
  const std::string command =
      "chromium --headless --no-sandbox --disable-gpu --user-data-dir=" + profile +
      " --virtual-time-budget=10000 --dump-dom file://" + dir + "/index.html 2>/dev/null";
  std::FILE* pipe = popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string dom;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, pipe)) > 0;) dom.append(buf, n);
  ASSERT_EQ(pclose(pipe), 0) << "chromium (tools/setup.sh installs it)";
  const std::size_t body = dom.find("<body");
  ASSERT_NE(body, std::string::npos) << dom.substr(0, 500);
  const std::string tag = dom.substr(body, dom.find('>', body) - body);
  const auto count = [&](const std::string& name) {
    const std::size_t at = tag.find(name + "=\"");
    return at == std::string::npos ? -1 : std::stoi(tag.substr(at + name.size() + 2));
  };
  EXPECT_GE(count("data-timeline"), 3) << tag;    // heard, supported, said, …
  EXPECT_GE(count("data-plan-nodes"), 3) << tag;  // a motivation's plan, a condition, a step
  EXPECT_GE(count("data-frames"), 10) << tag;
  EXPECT_EQ(count("data-frame-width"), 640) << tag;  // the camera's 640 x 480, as it is
  // The run's video, decoded and played by the browser in the page's <video> element.
  EXPECT_NE(tag.find("data-video=\"640x480 "), std::string::npos) << tag;
  EXPECT_TRUE(std::filesystem::exists(dir + "/video.mp4"));
  EXPECT_NE(dom.find("<ul class=\"plan-tree\"><li>"), std::string::npos);
  EXPECT_NE(dom.find("Touch the red square"), std::string::npos) << "the heard utterance";
}

}  // namespace
