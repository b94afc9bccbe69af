// The tools for people who run scenarios — `osm replay` passes for its own trace and
// finds the first divergence of an altered one; `osm golden` passes for the committed digests
// and fails for a changed run; `osm run DIR` runs a folder in parallel with a summary table and
// JUnit XML; `--video` writes an H.264 file; the HTML report, opened in headless Chromium,
// shows a timeline, a plan tree and a frame with its overlay; and `--bag` writes a ROS bag.
#include <gtest/gtest.h>

#include <signal.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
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

// Replaying a run that learned (its outcome store, `history:`) reads the store from a private
// copy: the store is as the run left it, byte for byte, however often the run is replayed.
TEST(Replay, ReplayingNeverWritesTheScenariosOutcomeStore) {
  const std::string dir = fresh_dir("osm_replay_store");
  const std::string scenario = write_temp(
      "osm_replay_store/touch.yaml",
      "seed: 5\nduration: 12\nmotivations: [collision, social]\nhistory: learned.sqlite\n"
      "scene:\n  objects:\n    - {id: red_block, shape: box, size: [0.05, 0.05, 0.05], color: "
      "red, mass: 0.1, at: [0.45, 0.1]}\nevents:\n  - {at: 2, say: \"touch the red block\"}\n"
      "expect:\n  - {touched: [red_block]}\n");
  const std::string trace = dir + "/touch.trace";
  ASSERT_EQ(osm("run --quiet --trace " + trace + " " + scenario).status, 0);
  const std::string learned = slurp(dir + "/learned.sqlite");
  ASSERT_FALSE(learned.empty()) << "the run wrote its outcomes";
  osm("replay " + trace);
  EXPECT_EQ(slurp(dir + "/learned.sqlite"), learned);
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
             "[0.4, 0]}\nevents:\n  - {at: 0.1, say: \"a bell \\x07 and \\xff\"}\n"
             "expect:\n  - {moved: a, min: 0.2}\n");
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
  // The suite is named by the folder (not its absolute path, which changes with every CI
  // workspace), with the machine's name and the skipped count CI systems read; what was said
  // reaches the narrative as XML 1.0 can hold it (no control characters).
  EXPECT_NE(xml.find("<testsuite name=\"osm_batch\" tests=\"2\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("skipped=\"0\""), std::string::npos) << xml;
  EXPECT_NE(xml.find(" hostname=\""), std::string::npos) << xml;
  EXPECT_EQ(xml.find('\x07'), std::string::npos) << xml;
  EXPECT_NE(xml.find("a bell  and \xC3\xBF"), std::string::npos) << xml;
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

// A CI matrix: `--shard K/N` for K = 1…N runs every scenario of the folder exactly once, in
// slices of about equal simulated time, the same on every machine; each JUnit file is valid XML
// and says its shard, so they merge.
TEST(Batch, ShardsRunEveryScenarioOnceAndTheirJUnitFilesMerge) {
  const std::string dir = fresh_dir("osm_shards");
  std::filesystem::create_directories(dir + "/b");
  for (int i = 0; i < 7; ++i) {
    write_temp("osm_shards/" + std::string(i % 2 ? "b/" : "") + "s" + std::to_string(i) + ".yaml",
               "duration: " + std::to_string(0.1 * (i + 1)) +
                   "\nscene:\n  objects:\n    - {id: a, shape: sphere, radius: 0.03, at: [0.4, "
                   "0]}\nexpect:\n  - {never: {moved: a, min: 0.2}}\n");
  }
  const std::string script = write_temp("osm_shards.py", R"(
import sys, xml.etree.ElementTree as ET
for path in sys.argv[1:]:
    suite = ET.parse(path).getroot().find('testsuite')
    shard = suite.find('properties/property[@name="shard"]').get('value')
    for case in suite.iter('testcase'):
        print('case', shard, case.get('classname') + '/' + case.get('name'))
)");
  std::string files;
  std::map<std::string, int> runs;  // scenario → how many shards ran it
  for (int k = 1; k <= 3; ++k) {
    const std::string junit = dir + "/shard" + std::to_string(k) + ".xml";
    const Result r = osm("run " + dir + " --shard " + std::to_string(k) + "/3 --junit " + junit);
    EXPECT_EQ(r.status, 0) << r.out;
    EXPECT_NE(r.out.find("shard " + std::to_string(k) + " of 3: "), std::string::npos) << r.out;
    files += " " + junit;
    // The same slice again: the same scenarios.
    const auto scenarios = [](const std::string& out) {
      std::set<std::string> names;
      std::istringstream words(out);
      for (std::string w; words >> w;) {
        if (w.ends_with(".yaml")) names.insert(w);
      }
      return names;
    };
    const std::set<std::string> once = scenarios(r.out);
    EXPECT_FALSE(once.empty()) << r.out;
    EXPECT_EQ(scenarios(osm("run " + dir + " --shard " + std::to_string(k) + "/3").out), once);
  }
  const Result read = osm_tools_test::shell("/usr/bin/python3 " + script + files);
  ASSERT_EQ(read.status, 0) << read.out;
  std::istringstream lines(read.out);
  std::set<std::string> shards;
  for (std::string word, shard, name; lines >> word >> shard >> name;) {
    ++runs[name];
    shards.insert(shard);
  }
  EXPECT_EQ(runs.size(), 7u) << read.out;
  for (const auto& [name, n] : runs) EXPECT_EQ(n, 1) << name << "\n" << read.out;
  EXPECT_EQ(shards, (std::set<std::string>{"1/3", "2/3", "3/3"})) << read.out;
  for (const char* bad : {"0/3", "4/3", "3", "a/b", "1/0", "1/3x"}) {
    const Result r = osm("run " + dir + " --shard " + bad);
    EXPECT_EQ(r.status, 2) << bad << "\n" << r.out;
    EXPECT_NE(r.out.find("--shard: expected K/N"), std::string::npos) << bad << "\n" << r.out;
  }
  EXPECT_EQ(osm("run " + dir + "/s0.yaml --shard 1/2").status, 2);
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

// `osm run --bag`, read back with Debian's Python rosbag (what rqt_bag and `rosbag play` read):
// the readings on the driver's topics a message a tick, the commands sent, the camera's frames
// as JPEG with their CameraInfo, /tf with every link, speech both ways, the planner's events on
// /rosout, and a marker for each object schema — deleted when the schema is (the removed
// block's).
TEST(Bag, ARunRecordedAsABagHoldsTheReadingsTheBeliefAndTheEvents) {
  const std::string bag = ::testing::TempDir() + "osm_run.bag";
  std::filesystem::remove(bag);
  const Result run =
      osm("run --quiet --bag " + bag + " " + kScenarios + "/faults/removed_while_reaching.yaml");
  if (run.status == 2 && run.out.find("built without ROS") != std::string::npos) {
    GTEST_SKIP() << "a build without ROS";
  }
  ASSERT_EQ(run.status, 0) << run.out;
  const std::string script = write_temp("osm_read_bag.py", R"(
import sys, rosbag
bag = rosbag.Bag(sys.argv[1])
for topic, info in sorted(bag.get_type_and_topic_info().topics.items()):
    print('topic', topic, info.msg_type, info.message_count)
links = set()
for _, m, _ in bag.read_messages(topics=['/tf', '/tf_static']):
    links.update(t.child_frame_id for t in m.transforms)
print('links', ' '.join(sorted(links)))
shown, deleted = set(), set()
for _, m, _ in bag.read_messages(topics=['/osm/belief']):
    for k in m.markers:
        if k.ns != 'object schemas': continue
        (shown if k.action == 0 else deleted).add(k.id)
print('shown', ' '.join(map(str, sorted(shown))))
print('deleted', ' '.join(map(str, sorted(deleted))))
for _, m, t in bag.read_messages(topics=['/rosout']):
    if '"type":"object"' in m.msg: print('object', m.msg)
for _, m, t in bag.read_messages(topics=['/trisk/speech/said']):
    print('said', m.data)
for _, m, t in bag.read_messages(topics=['/trisk/arm/command']):
    print('commanded', ' '.join(m.joint_names), len(m.points[0].positions),
          len(m.points[0].effort))
    break
print('end', bag.get_end_time())
)");
  const Result read = osm_tools_test::shell("/usr/bin/python3 " + script + " " + bag);
  ASSERT_EQ(read.status, 0) << read.out;
  const std::string& o = read.out;
  for (const char* line :
       {"topic /trisk/arm/joint_states sensor_msgs/JointState 2400\n",
        "topic /trisk/neck/joint_states sensor_msgs/JointState 2400\n",
        "topic /trisk/hand/finger_1/wrench geometry_msgs/WrenchStamped 2400\n",
        "topic /tf tf2_msgs/TFMessage 2400\n", "topic /tf_static tf2_msgs/TFMessage 1\n",
        "topic /trisk/speech/heard std_msgs/String 1\n",
        "topic /trisk/camera/image_raw/compressed sensor_msgs/CompressedImage ",
        "topic /trisk/arm/command trajectory_msgs/JointTrajectory ",
        "topic /trisk/hand/command trajectory_msgs/JointTrajectory ",
        "commanded shoulder_yaw shoulder_pitch elbow wrist_roll wrist_pitch tool_roll 6 6\n",
        "topic /trisk/camera/camera_info sensor_msgs/CameraInfo ",
        "topic /osm/belief visualization_msgs/MarkerArray ", "topic /rosout rosgraph_msgs/Log ",
        "said I can't find the red block\n", "shown 8 9\n", "end 24.0\n"}) {
    EXPECT_NE(o.find(line), std::string::npos) << line << "\n" << o;
  }
  for (const char* link : {" tool", " camera_optical", " finger_3_link", " head"}) {
    EXPECT_NE(o.substr(o.find("links")).find(link), std::string::npos) << link << "\n" << o;
  }
  // As many frames as CameraInfo messages, one each tenth of a second.
  const auto count = [&](const std::string& topic) -> long {
    const std::size_t at = o.find("topic " + topic + " ");
    if (at == std::string::npos) return 0;
    return std::atol(o.c_str() + o.rfind(' ', o.find('\n', at)) + 1);
  };
  EXPECT_EQ(count("/trisk/camera/image_raw/compressed"), count("/trisk/camera/camera_info"));
  EXPECT_GE(count("/trisk/camera/image_raw/compressed"), 200L);
  EXPECT_NE(o.find("object schema.created \"schema\":8,\"type\":\"object\""), std::string::npos)
      << o;
  // The removed block's schema, one of the two, is deleted; the other stays.
  EXPECT_TRUE(o.find("deleted 8\n") != std::string::npos ||
              o.find("deleted 9\n") != std::string::npos)
      << o;
}

// The camera in a bag: JPEG by default (what image_transport's compressed transport gives),
// decoded by Python (Debian's python3-pil) to the raw frame's pixels within JPEG's loss; raw
// on request; none; or at most so many a second.
TEST(Bag, ImagesAreCompressedByDefaultAndDecodeToTheRawFrames) {
  const std::string scenario = kScenarios + "/faults/removed_while_reaching.yaml";
  const auto bag = [&](const std::string& name, const std::string& options) {
    const std::string path = ::testing::TempDir() + "osm_images_" + name + ".bag";
    std::filesystem::remove(path);
    const Result run = osm("run --quiet --bag " + path + " " + options + " " + scenario);
    return run.status == 0 ? path : "failed: " + run.out;
  };
  const std::string compressed = bag("compressed", ""), raw = bag("raw", "--bag-images raw");
  const std::string none = bag("none", "--bag-images none");
  const std::string slow = bag("slow", "--bag-image-rate 2");
  if (compressed.find("built without ROS") != std::string::npos) GTEST_SKIP() << "no ROS";
  for (const std::string& b : {compressed, raw, none, slow}) {
    ASSERT_EQ(b.find("failed"), std::string::npos) << b;
  }
  const std::string script = write_temp("osm_bag_images.py", R"(
import io, sys, rosbag
from PIL import Image
def frames(path):
    out = {}
    bag = rosbag.Bag(path)
    for topic, m, t in bag.read_messages():
        if topic.startswith('/trisk/camera/image_raw'):
            out[m.header.stamp.to_nsec()] = (topic, m)
    return out
packed, raw = frames(sys.argv[1]), frames(sys.argv[2])
print('counts', len(packed), len(raw), len(frames(sys.argv[3])), len(frames(sys.argv[4])))
worst = 0
for stamp, (topic, m) in sorted(packed.items())[::12]:  # a sample of frames
    image = Image.open(io.BytesIO(m.data)).convert('RGB')
    _, r = raw[stamp]
    assert image.size == (r.width, r.height), (image.size, r.width, r.height)
    a, b = image.tobytes(), bytes(r.data)
    worst = max(worst, sum(abs(x - y) for x, y in zip(a, b)) / len(a))
    kind = (topic, m.format, r.encoding)
print('kind', *kind)
print('worst %.2f' % worst)
)");
  const Result read = osm_tools_test::shell("/usr/bin/python3 " + script + " " + compressed + " " +
                                            raw + " " + none + " " + slow);
  ASSERT_EQ(read.status, 0) << read.out;
  long packed = 0, raws = 0, nothing = -1, few = 0;
  double worst = 99;
  std::sscanf(read.out.c_str() + read.out.find("counts"), "counts %ld %ld %ld %ld", &packed, &raws,
              &nothing, &few);
  std::sscanf(read.out.c_str() + read.out.find("worst"), "worst %lf", &worst);
  EXPECT_GE(packed, 200) << read.out;
  EXPECT_EQ(packed, raws) << read.out;
  EXPECT_EQ(nothing, 0) << read.out;
  EXPECT_NEAR(few, 2 * 24, 2) << "at most 2 a simulated second over 24 s\n" << read.out;
  EXPECT_NE(
      read.out.find("kind /trisk/camera/image_raw/compressed rgb8; jpeg compressed bgr8 rgb8"),
      std::string::npos)
      << read.out;
  EXPECT_LT(worst, 6.0) << "mean difference per channel from the raw frame\n" << read.out;
  EXPECT_LT(std::filesystem::file_size(compressed) * 5, std::filesystem::file_size(raw));
}
