// The `osm` command line (tools/cli): exit statuses, --help on every subcommand, and that the
// demo's trace is the same bytes from one run of the program to the next.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <string>

#include "osm_process.hpp"

namespace {

using osm_tools_test::osm;
using osm_tools_test::Result;
using osm_tools_test::slurp;
using osm_tools_test::write_temp;

TEST(Cli, EverySubcommandHasHelp) {
  for (const char* sub : {"--help",
                          "demo --help",
                          "bench --help",
                          "bench scheduler --help",
                          "bench planner --help",
                          "bench sim --help",
                          "bench perception --help",
                          "bench scenario --help",
                          "bench language --help",
                          "run --help",
                          "train --help",
                          "replay --help",
                          "golden --help",
                          "soak --help",
                          "listen --help",
                          "speak --help",
                          "bench speech --help",
                          "bench tokens --help",
                          "bench placement --help",
                          "bench trace --help",
                          "token-test --help",
                          "sim-node --help"}) {
    Result r = osm(sub);
    EXPECT_EQ(r.status, 0) << sub;
    EXPECT_NE(r.out.find("usage: osm"), std::string::npos) << sub << ": " << r.out;
  }
}

// The figures are the benchmark's business; the test holds it to its keys and to the scripted
// pick-and-place actually placing the block.
TEST(Cli, SimBenchmarkReportsItsFiguresAndPlacesTheBlock) {
  Result r = osm("bench sim --json");
  EXPECT_EQ(r.status, 0) << r.out;
  for (const char* key :
       {"\"physics_ms_per_sim_s\": ", "\"render_ms_320x240\": ", "\"render_ms_640x480\": ",
        "\"real_time_factor\": ", "\"pick_and_place_ok\": true"}) {
    EXPECT_NE(r.out.find(key), std::string::npos) << key << " in " << r.out;
  }
}

// The language benchmark: its keys, each a positive time.
TEST(Cli, LanguageBenchmarkReportsItsFigures) {
  Result r = osm("bench language --json");
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* key :
       {"us_per_parse_5w", "us_per_parse_15w", "us_per_parse_40w", "us_per_resolution_100"}) {
    const std::size_t at = r.out.find(std::string("\"") + key + "\":");
    ASSERT_NE(at, std::string::npos) << key << " in " << r.out;
    EXPECT_GT(std::stod(r.out.substr(at + std::strlen(key) + 3)), 0.0) << key;
  }
  EXPECT_EQ(osm("bench language --fast").status, 2);
}

// What the robot makes of utterances, without the body: the objects a phrase refers to on the
// board, answers in the words of the board ("can" in "what can you see" is no shape word), an
// unknown word named, exit 1 when one utterance was not understood.
TEST(Cli, UnderstandSaysWhatEachUtteranceRefersToAndWhatTheRobotSays) {
  Result r =
      osm("understand \"touch the blue square\" \"what can you see on the table?\" "
          "\"frobnicate the red circle\" --board large --json");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("{\"text\":\"the blue square\",\"refers_to\":[\"large_blue_square\"]}"),
            std::string::npos)
      << r.out;
  const std::size_t seen = r.out.find("what can you see on the table?");
  ASSERT_NE(seen, std::string::npos) << r.out;
  const std::size_t said = r.out.find("\"said\":", seen);
  const std::string answer = r.out.substr(said, r.out.find('\n', said) - said);
  EXPECT_NE(answer.find("the red circle"), std::string::npos) << answer;
  EXPECT_EQ(answer.find(" can"), std::string::npos) << answer;
  EXPECT_NE(r.out.find("but not the word \\\"frobnicate\\\""), std::string::npos) << r.out;
  EXPECT_EQ(osm("understand").status, 2);
  EXPECT_EQ(osm("understand \"touch it\" --board huge").status, 2);
}

// "Are any of the circles white?" asks whether there is one; "which tokens are small and
// white?" names those that are both; a question mark inside a request ends a clause of it.
TEST(Cli, UnderstandAnswersWhetherAnyIsAndWhichAreBoth) {
  Result r =
      osm("understand \"are any of the circles white?\" \"is any of the squares black?\" "
          "\"which tokens are small and white?\" "
          "\"could you push the red circle back 5 cm? then touch the blue square\" "
          "\"what's blue on the table?\" \"would you say the large green square is big?\" "
          "\"do you think the small white circle is a square?\" \"how many squares have we got?\" "
          "\"can you see a white square and also a black circle?\" --board all --json");
  EXPECT_EQ(r.status, 0) << r.out;
  for (const char* said :
       {"\"said\":[\"yes, there are two: the small white circle and the large white circle\"]",
        "\"said\":[\"no, none is black\"]",
        "\"said\":[\"the small white circle and the small white square\"]",
        "\"said\":[\"the small blue circle, the small blue square, the large blue circle and the "
        "large blue square\"]",
        "\"said\":[\"yes\"]", "\"said\":[\"no, it is a circle\"]", "\"said\":[\"there are ten\"]",
        "\"said\":[\"no: I see no black circle\"]", "{\"fragment\":\"Push\"",
        "{\"fragment\":\"Tap\""}) {
    EXPECT_NE(r.out.find(said), std::string::npos) << said << " in " << r.out;
  }
}

TEST(Cli, TraceBenchmarkReportsItsFigures) {
  Result r = osm("bench trace --json");
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* key :
       {"ns_per_record_written", "ns_per_record_nlohmann", "ns_per_record_read"}) {
    const std::size_t at = r.out.find(std::string("\"") + key + "\":");
    ASSERT_NE(at, std::string::npos) << key << " in " << r.out;
    EXPECT_GT(std::stod(r.out.substr(at + std::strlen(key) + 3)), 0.0) << key;
  }
}

// The scenario benchmark: its keys, shares that add up to the whole run, and the scenario's
// own result; a missing or malformed scenario is bad input.
TEST(Cli, ScenarioBenchmarkSplitsTheRunsTimeAndRunsTheScenario) {
  Result r = osm("bench scenario " + std::string(OSM_SOURCE_DIR) +
                 "/scenarios/checks/push-block.yaml --json");
  ASSERT_EQ(r.status, 0) << r.out;
  double sum = 0;
  for (const char* key :
       {"physics_share", "render_share", "perception_share", "engine_share", "setup_share"}) {
    const std::size_t at = r.out.find(std::string("\"") + key + "\": ");
    ASSERT_NE(at, std::string::npos) << key << " in " << r.out;
    const double share = std::stod(r.out.substr(at + std::strlen(key) + 4));
    EXPECT_GT(share, 0.0) << key;
    sum += share;
  }
  // Five shares printed to three places: each rounded by up to 0.0005.
  EXPECT_NEAR(sum, 1.0, 5 * 0.0005 + 1e-9);
  for (const char* key : {"\"real_time_factor\": ", "\"wall_s\": ", "\"sim_s\": 3.0",
                          "\"met\": 9, \"expectations\": 9"}) {
    EXPECT_NE(r.out.find(key), std::string::npos) << key << " in " << r.out;
  }
  EXPECT_EQ(osm("bench scenario").status, 2);
  Result missing = osm("bench scenario /nonexistent/scenario.yaml");
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.out.find("/nonexistent/scenario.yaml"), std::string::npos) << missing.out;
}

// The Token Test board benchmark: its keys, shares in [0, 1], the trials asked for; bad
// arguments named.
TEST(Cli, TokensBenchmarkReportsItsFigures) {
  Result r = osm("bench tokens --boards 1 --touches 1 --seed 5 --json");
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* key :
       {"color_accuracy", "shape_accuracy", "size_accuracy", "touch_success", "touched_other_rate",
        "location_error_p95_m", "sim_s_per_touch", "real_time_factor"}) {
    const std::size_t at = r.out.find(std::string("\"") + key + "\": ");
    ASSERT_NE(at, std::string::npos) << key << " in " << r.out;
    const double v = std::stod(r.out.substr(at + std::strlen(key) + 4));
    EXPECT_GE(v, 0.0) << key;
    if (std::string(key).find("accuracy") != std::string::npos || key[0] == 't') {
      EXPECT_LE(v, 1.0) << key;
    }
  }
  EXPECT_NE(r.out.find("\"tokens\": 20"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"touch_trials\": 1"), std::string::npos) << r.out;
  Result bad = osm("bench tokens --gap 0.5");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.out.find("--gap: must be from 0 to 0.1, not 0.5"), std::string::npos) << bad.out;
  EXPECT_EQ(osm("bench tokens --boards 0").status, 2);
}

// The placement benchmark: one board, one relation — its figures, shares in [0, 1], the run
// asked for and no other; bad arguments named.
TEST(Cli, PlacementBenchmarkReportsItsFigures) {
  Result r = osm("bench placement --boards 1 --relations beside --seed 3 --json");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("\"runs\": 1,"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"beside\": {\"runs\": 1,"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("\"on\": {"), std::string::npos) << "only the relation asked: " << r.out;
  for (const char* key : {"success", "miss_p95_m", "failed_carries_per_100", "real_time_factor"}) {
    const std::size_t at = r.out.rfind(std::string("\"") + key + "\": ");
    ASSERT_NE(at, std::string::npos) << key << " in " << r.out;
    const double v = std::stod(r.out.substr(at + std::strlen(key) + 4));
    EXPECT_GE(v, 0.0) << key;
    if (std::string(key) == "success") {
      EXPECT_LE(v, 1.0);
    }
  }
  Result bad = osm("bench placement --relations under");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.out.find("--relations"), std::string::npos) << bad.out;
}

// osm token-test scores each item by its rule and says what the robot did: of two items, the
// one whose rule names the token said passes, the one whose rule names another fails (exit 1),
// in the JSON the issue asks for; a bad items file is refused naming its line (exit 2).
TEST(Cli, TokenTestScoresEachItemByItsRule) {
  const std::string items =
      write_temp("osm_token_test_items.txt",
                 "# two items\n"
                 "I | Touch the red circle. | [{touched: [large_red_circle], only: true}]\n"
                 "I | Touch the red circle. | [{touched: [large_blue_circle]}]\n");
  Result r = osm("token-test --items " + items + " --seed 3 --jobs 2 --json");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(
      r.out.find("\"passed\":1,\"given\":2,\"parts\":[{\"part\":\"I\",\"passed\":1,\"given\":2}]"),
      std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("{\"part\":\"I\",\"number\":1,\"line\":2,\"text\":\"Touch the red circle.\","
                       "\"passed\":true"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("\"passed\":false,\"did\":\"touched [large_red_circle at "),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find(" s], said \\\"okay\\\"; not met: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("[2/2]"), std::string::npos) << "progress on the terminal: " << r.out;
  const std::string bad =
      write_temp("osm_token_test_bad.txt",
                 "I | Touch the red circle. | [{touched: [large_red_circle]}]\n"
                 "VI | Touch the red circle. | [{touched: [large_red_circle]}]\n");
  Result refused = osm("token-test --items " + bad);
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.out.find(bad + ":2: part: 'VI' is none of I, II, III, IV, V"),
            std::string::npos)
      << refused.out;
  EXPECT_EQ(osm("token-test --parts VI").status, 2);
}

TEST(Cli, BadUsageExitsWithTwoAndSaysWhy) {
  Result none = osm("");
  EXPECT_EQ(none.status, 2);
  Result unknown = osm("fly");
  EXPECT_EQ(unknown.status, 2);
  EXPECT_NE(unknown.out.find("unknown subcommand 'fly'"), std::string::npos);
  Result ticks = osm("demo --ticks many");
  EXPECT_EQ(ticks.status, 2);
  EXPECT_NE(ticks.out.find("osm demo: --ticks: takes a whole number, not 'many'"),
            std::string::npos)
      << ticks.out;
  Result extra = osm("replay a.jsonl b.jsonl");
  EXPECT_EQ(extra.status, 2);
  EXPECT_NE(extra.out.find("osm replay: The following argument was not expected: b.jsonl"),
            std::string::npos)
      << extra.out;
  EXPECT_NE(extra.out.find("usage: osm replay TRACE"), std::string::npos) << extra.out;
  Result choice = osm("run --hal ros2 x.yaml");
  EXPECT_EQ(choice.status, 2);
  EXPECT_NE(choice.out.find("--hal: ros2 not in {sim,ros}"), std::string::npos) << choice.out;
  EXPECT_EQ(osm("bench nothing").status, 2);
  EXPECT_EQ(osm("demo --trace /nonexistent-dir/t.jsonl").status, 2);
  const std::string garbage = ::testing::TempDir() + "osm_cli_garbage.osmdb";
  {
    std::FILE* f = std::fopen(garbage.c_str(), "w");
    std::fputs("these are not the outcomes you are looking for, not even close to a database", f);
    std::fclose(f);
  }
  Result store = osm("demo --quiet --store " + garbage);
  EXPECT_EQ(store.status, 2);
  EXPECT_NE(store.out.find(garbage + ": not an OSM outcome store"), std::string::npos) << store.out;
}

TEST(Cli, RunChecksAScenarioAndExitsByItsResult) {
  Result ok =
      osm(std::string("run --quiet ") + OSM_SOURCE_DIR + "/scenarios/checks/push-block.yaml");
  EXPECT_EQ(ok.status, 0) << ok.out;
  EXPECT_NE(ok.out.find("9 of 9 expectations met"), std::string::npos) << ok.out;

  const std::string failing =
      write_temp("osm_failing.yaml",
                 "duration: 0.5\n"
                 "scene:\n  objects:\n"
                 "    - {id: a, shape: sphere, radius: 0.03, at: [0.4, 0]}\n"
                 "expect:\n  - {moved: a, min: 0.2}\n");
  Result bad = osm("run " + failing);
  EXPECT_EQ(bad.status, 1) << bad.out;
  EXPECT_NE(bad.out.find("FAILED  " + failing + ":6 {moved: a, min: 0.2} — moved 0.000 m"),
            std::string::npos)
      << bad.out;

  const std::string malformed = write_temp("osm_malformed.yaml", "duration: 1\nseed: -3\n");
  Result wrong = osm("run " + malformed);
  EXPECT_EQ(wrong.status, 2);
  EXPECT_NE(wrong.out.find(malformed + ":2: field 'seed': expected a whole number"),
            std::string::npos)
      << wrong.out;
  EXPECT_EQ(osm("run /nonexistent/scenario.yaml").status, 2);
  const std::string no_robot = write_temp("osm_no_robot.yaml", "duration: 1\nrobot: hal9000\n");
  Result robot = osm("run " + no_robot);
  EXPECT_EQ(robot.status, 2);
  EXPECT_NE(robot.out.find(no_robot + ":2: field 'robot': no robot model 'hal9000'"),
            std::string::npos)
      << robot.out;
  EXPECT_EQ(osm("run --help").status, 0);
}

// Writes fail loudly: a trace that cannot be written whole (here /dev/full, as a full disk) is
// exit 2 naming the file, not a pass with a cut trace; --trace naming the scenario itself is
// refused before anything is overwritten.
TEST(Cli, RunRefusesATraceItCannotWriteAndNeverOverwritesTheScenario) {
  const std::string text =
      "duration: 0.5\nscene:\n  objects:\n    - {id: a, shape: sphere, radius: 0.03, at: [0.4, "
      "0]}\n";
  const std::string scenario = write_temp("osm_write_fails.yaml", text);
  if (std::filesystem::exists("/dev/full")) {
    const Result full = osm("run --quiet " + scenario + " --trace /dev/full");
    EXPECT_EQ(full.status, 2) << full.out;
    EXPECT_NE(full.out.find("osm run: writing the trace failed: cannot write /dev/full: "),
              std::string::npos)
        << full.out;
  }
  // A run stopped part way (here: its trace passed --max-trace-mb) leaves the file that was at
  // the trace's path as it was, and no part-written file beside it.
  const std::string kept = write_temp("osm_kept.trace", "an earlier trace\n");
  const Result cut =
      osm(std::string("run --quiet ") + OSM_SOURCE_DIR +
          "/scenarios/thesis/interaction1_explore.yaml --trace " + kept + " --max-trace-mb 1");
  EXPECT_EQ(cut.status, 2) << cut.out;
  EXPECT_EQ(slurp(kept), "an earlier trace\n");
  for (const auto& e :
       std::filesystem::directory_iterator(std::filesystem::path(kept).parent_path())) {
    EXPECT_EQ(e.path().filename().string().find("osm_kept.trace.partial"), std::string::npos)
        << e.path();
  }
  // Written whole, it replaces the earlier one.
  EXPECT_EQ(osm("run --quiet " + scenario + " --trace " + kept).status, 0);
  EXPECT_TRUE(slurp(kept).starts_with("{\"trace\":\"osm\""));
  const Result self = osm("run --quiet " + scenario + " --trace " + scenario);
  EXPECT_EQ(self.status, 2) << self.out;
  EXPECT_NE(self.out.find("is the scenario file; it would be overwritten"), std::string::npos)
      << self.out;
  EXPECT_EQ(slurp(scenario), text);
}

// --frames writes the camera's frames as PNG at the scenario's camera rate and resolution.
TEST(Cli, RunWritesCameraFramesOnRequest) {
  const std::string scenario = write_temp(
      "osm_frames.yaml", "duration: 1\nrobot: {camera: {width: 160, height: 120, rate: 5}}\n");
  const std::string dir = ::testing::TempDir() + "osm_frames";
  std::filesystem::remove_all(dir);
  Result r = osm("run --quiet --frames " + dir + " " + scenario);
  ASSERT_EQ(r.status, 0) << r.out;
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  ASSERT_EQ(names.size(), 5u);  // 1 s at 5 frames a second
  EXPECT_EQ(names[0], "frame-000000.png");
  EXPECT_EQ(names[1], "frame-000020.png");  // every 20 ticks of 10 ms
  const std::string png = slurp(dir + "/frame-000000.png");
  ASSERT_GT(png.size(), 24u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned char>(png[at]) << 24) |
           (static_cast<unsigned char>(png[at + 1]) << 16) |
           (static_cast<unsigned char>(png[at + 2]) << 8) | static_cast<unsigned char>(png[at + 3]);
  };
  EXPECT_EQ(be32(16), 160);  // IHDR width and height
  EXPECT_EQ(be32(20), 120);
}

TEST(Cli, TrainColorsWritesLabelledExamplesFromRenderedScenes) {
  const std::string out = ::testing::TempDir() + "osm_colors.train";
  Result r = osm("train colors --render 1 --per-label 20 --out " + out);
  ASSERT_EQ(r.status, 0) << r.out;
  const std::string text = slurp(out);
  EXPECT_NE(text.find("\nbackground floor robot table\n"), std::string::npos) << text;
  for (const char* label : {"\nred ", "\ngreen ", "\nblue ", "\nyellow ", "\nwhite ", "\nblack ",
                            "\ngray ", "\ntable ", "\nfloor ", "\nrobot "}) {
    std::size_t n = 0;
    for (auto at = text.find(label); at != std::string::npos; at = text.find(label, at + 1)) ++n;
    EXPECT_EQ(n, 20u) << label;
  }
  EXPECT_EQ(osm("train colors --out " + out).status, 2) << "no images and no --render";
  EXPECT_EQ(osm("train sounds --render 1 --out " + out).status, 2);
  EXPECT_EQ(osm("train shapes --out " + out + " a.png b.png").status, 2) << "shapes: --render only";
  const std::string shapes = ::testing::TempDir() + "osm_shapes.train";
  Result s = osm("train shapes --render 1 --out " + shapes);
  ASSERT_EQ(s.status, 0) << s.out;
  const std::string examples = slurp(shapes);
  for (const char* label : {"\nblock ", "\nball ", "\ncylinder ", "\napple "}) {
    EXPECT_NE(examples.find(label), std::string::npos) << label << " in " << examples;
  }
  EXPECT_EQ(osm("train colors --out " + out + " missing.png missing-labels.png").status, 2);
}

// Speech from and to audio: what a recording says, a sentence spoken into a file and
// heard back, the robot's utterances spoken into a folder, and bad input named. A build without
// speech refuses each with exit status 2.
TEST(Cli, ListenSpeakAndRunSpeakWorkWithAudioFiles) {
  const std::string wav = std::string(OSM_SOURCE_DIR) + "/scenarios/speech/touch_green_and_red.wav";
  Result heard = osm("listen " + wav);
  if (heard.status == 2 && heard.out.find("built without speech") != std::string::npos) {
    GTEST_SKIP() << heard.out;
  }
  ASSERT_EQ(heard.status, 0) << heard.out;
  EXPECT_EQ(heard.out, "touch the green block and the red block\n");

  const std::string spoken = ::testing::TempDir() + "osm-speak.wav";
  ASSERT_EQ(osm("speak 'What color is the ball?' " + spoken).status, 0);
  EXPECT_EQ(osm("listen " + spoken).out, "what color is the ball\n");

  const std::string text = write_temp("osm-not-audio.wav", "words, not audio");
  Result bad = osm("listen " + text);
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.out.find(text + ": not a WAV file"), std::string::npos) << bad.out;
  EXPECT_EQ(osm("speak 'only one argument'").status, 2);

  const std::string dir = ::testing::TempDir() + "osm-said";
  std::filesystem::remove_all(dir);
  const std::string scenario = write_temp("osm_asks.yaml",
                                          "duration: 3\nmotivations: [social]\nevents:\n"
                                          "  - {at: 0.5, say: \"What did you touch?\"}\n");
  Result run = osm("run " + scenario + " --quiet --speak " + dir);
  ASSERT_EQ(run.status, 0) << run.out;
  std::size_t files = 0;
  for (const auto& f : std::filesystem::directory_iterator(dir)) {
    EXPECT_EQ(f.path().filename().string().rfind("said-001-", 0), 0u) << f.path();
    EXPECT_GT(std::filesystem::file_size(f.path()), 10000u);  // a spoken answer, not a header
    ++files;
  }
  EXPECT_EQ(files, 1u);
}

TEST(Cli, DemoTraceIsIdenticalAcrossRuns) {
  const std::string a = ::testing::TempDir() + "osm_demo_a.jsonl";
  const std::string b = ::testing::TempDir() + "osm_demo_b.jsonl";
  Result ra = osm("demo --quiet --trace " + a);
  Result rb = osm("demo --quiet --trace " + b);
  ASSERT_EQ(ra.status, 0) << ra.out;
  ASSERT_EQ(rb.status, 0) << rb.out;
  const std::string ta = slurp(a);
  EXPECT_GT(ta.size(), 1000u);
  EXPECT_EQ(ta, slurp(b));
  EXPECT_EQ(ra.out, rb.out);
  // What the demo is about happened: the collision response preempted the exploration, the
  // faulty sensor failed alone, and the exploration still succeeded.
  EXPECT_NE(ta.find(R"("ev":"plan.supported","pid":6,"motivation":"curiosity")"),
            std::string::npos);
  EXPECT_NE(ta.find(R"("ev":"plan.supported","pid":8,"motivation":"collision","score":0.95)"),
            std::string::npos);
  EXPECT_NE(ta.find(R"("ev":"process.suspended","pid":7)"), std::string::npos)
      << "the exploring action lost the arm to the withdrawal";
  EXPECT_NE(ta.find(R"("pid":5,"ok":false,"reason":"exception: encoder read out of range")"),
            std::string::npos);
  EXPECT_NE(ra.out.find("Explore succeeded"), std::string::npos) << ra.out;
}

}  // namespace
