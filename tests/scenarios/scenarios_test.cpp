// The scenario runner (sim/scenario*.hpp) and every scenario in scenarios/: each runs with its
// expectations met and the trace whose digest tests/golden/ holds (sim/trace_digest.hpp); the
// same scenario twice gives the same trace hash; a malformed scenario is
// refused naming file, line and field; a failed expectation reports what was seen instead.
#include <gtest/gtest.h>
#include <re2/re2.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "behaviors/trisk.hpp"
#include "sim/scenario_run.hpp"
#include "sim/token_trial.hpp"
#include "sim/trace_digest.hpp"
#include "tests/run_observers.hpp"
#include "tests/scenario_refusal.hpp"
#include "tests/trisk_model.hpp"
#include "tests/trisk_run.hpp"
#ifdef OSM_SPEECH
#include "hal/speech/recognizer.hpp"
#endif

#include <unistd.h>

namespace osm::sim {
namespace {

using test::OnNarrate;
using test::OnRecord;

const std::string kRoot = OSM_SOURCE_DIR;

const hal::RobotModel& model() { return test::trisk_model(); }

// The runner with the Trisk behaviors, as `osm run` uses it.
RunOptions with_behaviors(std::optional<std::uint32_t> seed = std::nullopt) {
  RunOptions o;
  o.seed = seed;
  o.install = test::trisk_run_options().install;
#ifdef OSM_SPEECH
  o.listen = [](const std::string& wav) {
    static const auto ears = hal::speech::trisk_recognizer(kRoot + "/behaviors/language");
    return ears->decode_file(wav);
  };
#endif
  return o;
}

// A scenario whose person speaks from recorded audio (say_audio) needs a build with speech.
bool speaks_audio(const std::string& file) {
  const Scenario s = load_scenario(file);
  return std::any_of(s.events.begin(), s.events.end(),
                     [](const Event& e) { return e.kind == Event::Kind::SayAudio; });
}

void write(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

std::vector<std::string> scenario_files() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(kRoot + "/scenarios")) {
    if (e.path().extension() == ".yaml") out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// The trace is the one tests/golden/ holds the digest of — unless the digest was made
// on a machine whose floating point rounds differently (then it cannot be compared, and says so).
void expect_golden(const std::string& file, const TraceDigest& now) {
  const std::string path = golden_path(kRoot + "/tests/golden", kRoot + "/scenarios", file);
  std::ifstream in(path);
  ASSERT_TRUE(in) << file << ": no golden digest " << path << " (osm golden update " << file
                  << " makes it)";
  std::stringstream text;
  text << in.rdbuf();
  const TraceDigest golden = parse_digest(text.str(), path);
  if (golden.platform != now.platform) {
    std::printf(
        "note: %s was made where floating point differs (platform %016llx, here %016llx)"
        "; not compared\n",
        path.c_str(), static_cast<unsigned long long>(golden.platform),
        static_cast<unsigned long long>(now.platform));
    return;
  }
  std::string diff;
  for (const std::string& line : golden_differences(golden, now)) diff += "\n  " + line;
  EXPECT_TRUE(diff.empty()) << file << ": the trace is not the golden one:" << diff
                            << "\n  (a deliberate change: osm golden update " << file << ")";
}

void expect_met(const std::string& file) {
  RunOptions o = with_behaviors();
  if (!o.listen && speaks_audio(file)) return;  // a build without speech refuses it
  const Scenario s = load_scenario(file);       // the report points into it
  TraceDigester digester;
  o.observers = {&digester};
  const RunReport r = run_scenario(s, model(), o);
  for (const auto& x : r.results) {
    EXPECT_TRUE(x.met) << file << ":" << x.expectation->line << " " << x.expectation->text << " — "
                       << x.observed;
  }
  expect_golden(file, digester.finish());
}

bool in_token_test(const std::string& file) { return file.find("/token_test/") != file.npos; }

// The sanitizer build, which finds memory and undefined-behaviour faults rather than behaviour
// ones, runs a sample of the scenarios: every third of the others and every other file of each
// Token Test half (the debug build runs them all).
#if defined(__SANITIZE_ADDRESS__)
constexpr std::size_t kScenarioStride = 3;
constexpr std::size_t kTokenStride = 4;
#else
constexpr std::size_t kScenarioStride = 1;
constexpr std::size_t kTokenStride = 2;
#endif

TEST(Scenarios, EveryScenarioMeetsItsExpectations) {
  std::vector<std::string> files;
  for (const std::string& f : scenario_files()) {
    if (!in_token_test(f)) files.push_back(f);
  }
  ASSERT_FALSE(files.empty());
  for (std::size_t i = 0; i < files.size(); i += kScenarioStride) expect_met(files[i]);
}

// The Token Test scenarios, in two halves (alternate files) that meson runs side by side.
struct TokenTestHalf : ::testing::TestWithParam<int> {};
TEST_P(TokenTestHalf, EveryScenarioMeetsItsExpectations) {
  std::vector<std::string> files;
  for (const std::string& f : scenario_files()) {
    if (in_token_test(f)) files.push_back(f);
  }
  ASSERT_GE(files.size(), 40u);
  for (std::size_t i = static_cast<std::size_t>(GetParam()); i < files.size(); i += kTokenStride) {
    expect_met(files[i]);
  }
}
INSTANTIATE_TEST_SUITE_P(Scenarios, TokenTestHalf, ::testing::Values(0, 1));

// The ten-object perception scenario holds for five seeds (camera noise, physics).
TEST(Scenarios, TenObjectsPassesForFiveSeeds) {
  const Scenario s = load_scenario(kRoot + "/scenarios/perception/ten_objects.yaml");
  for (std::uint32_t seed = 11; seed <= 15; ++seed) {
    const RunReport r = run_scenario(s, model(), with_behaviors(seed));
    for (const auto& x : r.results) {
      EXPECT_TRUE(x.met) << "seed " << seed << ": " << x.expectation->text << " — " << x.observed;
    }
  }
}

// The thesis's interactions hold for five seeds (physics, camera noise), so they are
// not tuned to one, and each goes the way the thesis tells it: the battery's slip fails the
// MoveObjectTo (Interaction 2), the told weight switches the running plan (3, starting from what
// Interaction 2 learned), a collision is answered by the collision reaction (4), the
// touch tracker claims the contact (4), and the disagreement makes a schema (5). (The
// sanitizer build, where every run is several times slower, leaves the sweep to the debug one.)
TEST(Scenarios, ThesisInteractionsPassForFiveSeedsTheWayTheThesisTellsThem) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "seed sweep: debug build only";
#endif
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {"interaction1_explore", {"\"class\":\"Explore\",\"pid\"", "\"ok\":true"}},
      {"interaction2_group_slip",
       {"\"class\":\"MoveObjectTo\",\"pid\"",
        "\"ok\":false,\"reason\":\"step 2: LiftUp failed: "
        "it slipped out of the hand\""}},
      {"interaction3_heavy_apple", {"\"class\":\"MoveObjectTo\"", "\"why\":\"replaced\""}},
      {"interaction4_collision_claim", {"\"class\":\"AvoidCollision\",\"pid\""}},
      {"interaction5_swap", {"\"class\":\"LiftUp\"", "the hand holds something else"}},
  };
  for (const auto& [name, told] : cases) {
    const Scenario s = load_scenario(kRoot + "/scenarios/thesis/" + name + ".yaml");
    for (std::uint32_t seed = 11; seed <= 15; ++seed) {
      RunOptions o = with_behaviors(seed);
      std::vector<std::string> narrative;
      OnNarrate tell([&](const std::string& line) { narrative.push_back(line); });
      o.observers = {&tell};
      const RunReport r = run_scenario(s, model(), o);
      for (const auto& x : r.results) {
        EXPECT_TRUE(x.met) << name << " seed " << seed << ": " << x.expectation->text << " — "
                           << x.observed;
      }
      const bool happened = std::any_of(narrative.begin(), narrative.end(), [&](const auto& l) {
        return std::all_of(told.begin(), told.end(),
                           [&](const std::string& part) { return l.find(part) != l.npos; });
      });
      EXPECT_TRUE(happened) << name << " seed " << seed << ": no narrative line with "
                            << told.front();
    }
  }
}

// thesis §5.2: Parts I-IV of the Token Test on boards laid out from seeds the test chose, dense
// (2 cm between neighbouring circles) and sparse, each item's tokens drawn from the seed: the
// hand touches exactly the tokens named, in order. (`osm bench tokens` measures many more boards.)
TEST(Scenarios, TokenTestPartsOneToFourOnBoardsTheTestChose) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "board sample: debug build only";
#endif
  struct Part {
    const char* name;
    BoardSpec::Tokens tokens;
    std::size_t touches;  // tokens named in the item
    bool sizes;           // named with their size
    double gap;
  };
  const Part parts[] = {{"I", BoardSpec::Tokens::Large, 1, false, 0.02},
                        {"II", BoardSpec::Tokens::All, 1, true, 0.02},
                        {"III", BoardSpec::Tokens::Large, 2, false, 0.02},
                        {"IV", BoardSpec::Tokens::All, 2, true, 0.02},
                        {"II sparse", BoardSpec::Tokens::All, 1, true, 0.04},
                        {"IV sparse", BoardSpec::Tokens::All, 2, true, 0.04}};
  std::uint32_t seed = 7001;
  for (const Part& part : parts) {
    std::vector<TokenKind> tokens = board_tokens(part.tokens);
    std::mt19937_64 pick(seed);
    for (std::size_t i = tokens.size() - 1; i > 0; --i) {
      std::swap(tokens[i], tokens[static_cast<std::size_t>(pick() % (i + 1))]);
    }
    tokens.resize(part.touches);
    const TokenTrial trial =
        touch_trial({.tokens = part.tokens, .gap = part.gap}, seed, tokens, part.sizes);
    const Scenario s = trial_scenario(trial);
    const RunReport r = run_scenario(s, model(), with_behaviors());
    std::string touched;
    for (const auto& t : r.touched) touched += " " + t.id;
    EXPECT_TRUE(r.all_met()) << "Part " << part.name << ", board " << seed << ": \"" << trial.say
                             << "\" touched" << touched << "; said \""
                             << (r.said.empty() ? "" : r.said.back()) << "\"";
    ++seed;
  }
}

// A behaviour that changes (here the size categoriser's threshold) makes another trace
// from the moment it acts, and the golden comparison says so: the hashes, the first second that
// differs (after the start, which is the same), and any kinds of record whose counts changed.
TEST(Scenarios, TheGoldenDigestCatchesAChangedBehaviour) {
  const Scenario s = load_scenario(kRoot + "/scenarios/thesis/interaction1_explore.yaml");
  const auto digest = [&](behaviors::PerceptionConfig config) {
    RunOptions o = with_behaviors();
    o.install = [config](Engine& engine, Planning& planning, ScenarioWorld& world,
                         const Scenario& sc) {
      return std::shared_ptr<void>(behaviors::start_trisk(
          engine, world.robot(), kRoot + "/behaviors", &planning, sc.motivations, config));
    };
    TraceDigester digester;
    o.observers = {&digester};
    run_scenario(s, model(), o);
    return digester.finish();
  };
  const TraceDigest as_built = digest({});
  behaviors::PerceptionConfig changed;
  changed.large_width = 0.2;  // every object small
  const TraceDigest other = digest(changed);
  EXPECT_TRUE(golden_differences(as_built, as_built).empty());
  const std::vector<std::string> diff = golden_differences(as_built, other);
  ASSERT_GE(diff.size(), 2u);
  EXPECT_EQ(diff[0].rfind("trace hash ", 0), 0u) << diff[0];
  EXPECT_EQ(diff[1].rfind("first differs between ", 0), 0u) << diff[1];
  EXPECT_EQ(diff[1].find("between 0 s"), std::string::npos) << "the start is the same: " << diff[1];
  for (std::size_t i = 2; i < diff.size(); ++i) {  // kinds whose counts changed, if any did
    EXPECT_NE(diff[i].find(": "), std::string::npos) << diff[i];
  }
  // The digest's text reads back as itself.
  const TraceDigest back = parse_digest(to_text(other), "digest");
  EXPECT_TRUE(golden_differences(other, back).empty());
  EXPECT_EQ(back.kinds, other.kinds);
  EXPECT_EQ(back.seconds, other.seconds);
}

TEST(Scenarios, SameScenarioTwiceGivesTheSameTraceHash) {
  const Scenario s = load_scenario(kRoot + "/scenarios/checks/push-block.yaml");
  const RunReport a = run_scenario(s, model(), with_behaviors());
  const RunReport b = run_scenario(s, model(), with_behaviors());
  EXPECT_EQ(a.trace_hash, b.trace_hash);
  EXPECT_GT(a.trace_events, 0u);
}

// A scenario with `after:` runs the other first and starts from the outcome database it wrote
// (thesis Interaction 3 starts from what Interaction 2 learned): the earlier run's outcomes are
// in the trace's start record and its expectations in the report; the database is private to
// the chain, so a second run gives the same trace, and it is gone afterwards.
TEST(Scenarios, AfterStartsFromTheDatabaseTheEarlierRunWrote) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "osm-after";
  std::filesystem::create_directories(dir);
  write(dir / "first.yaml",
        "seed: 2\nduration: 14\nmotivations: [collision, social]\nscene:\n  objects:\n"
        "    - {id: battery, shape: box, size: [0.05, 0.05, 0.05], color: gray, mass: 2.5, at: "
        "[0.50, -0.12]}\n"
        "    - {id: green_block, shape: box, size: [0.05, 0.05, 0.05], color: green, mass: 0.1, "
        "at: [0.40, 0.18]}\n"
        "events:\n  - {at: 2.0, say: \"touch the green block\"}\n"
        "expect:\n  - {touched: [green_block]}\n");
  write(dir / "then.yaml", "duration: 0.5\nafter: first.yaml\nexpect:\n  - {schemas: [0, 0]}\n");
  const Scenario s = load_scenario((dir / "then.yaml").string());
  ASSERT_TRUE(s.after);
  const auto run = [&] {
    std::FILE* trace = std::tmpfile();
    RunOptions o = with_behaviors();
    o.trace = trace;
    const RunReport r = run_scenario(s, model(), o);
    std::rewind(trace);
    std::string start(512, '\0');
    start.resize(std::fread(start.data(), 1, start.size(), trace));
    std::fclose(trace);
    return std::pair{r, start};
  };
  const auto [a, start] = run();
  ASSERT_EQ(a.results.size(), 2u);
  EXPECT_EQ(a.results[0].expectation->text, "{touched: [green_block]}");
  EXPECT_TRUE(a.all_met()) << a.results[0].observed;
  // The outcomes the first run wrote (its Tap fragment's at least) are what the second remembers.
  const std::size_t at = start.find("\"outcomes\":");
  ASSERT_NE(at, std::string::npos) << start;
  EXPECT_GE(std::stoi(start.substr(at + 11)), 1) << start;
  EXPECT_NE(start.find("\"after\":\""), std::string::npos) << start;
  const auto [b, again] = run();
  EXPECT_EQ(a.trace_hash, b.trace_hash);
  for (const auto& e :
       std::filesystem::directory_iterator(std::filesystem::temp_directory_path())) {
    EXPECT_NE(e.path().filename().string().rfind("osm-outcomes-" + std::to_string(::getpid()), 0),
              0u)
        << e.path() << " left behind";
  }
  // Bad chains are refused naming the file, the line and the field.
  write(dir / "loop.yaml", "duration: 1\nafter: loop.yaml\n");
  write(dir / "both.yaml", "duration: 1\nhistory: h.db\nafter: first.yaml\n");
  write(dir / "lost.yaml", "duration: 1\nafter: nowhere.yaml\n");
  const auto refusal = [&](const char* name) {
    try {
      load_scenario((dir / name).string());
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(refusal("loop.yaml"), (dir / "loop.yaml").string() +
                                      ":2: field 'after': 'loop.yaml' leads back to this scenario");
  EXPECT_EQ(refusal("both.yaml")
                .rfind((dir / "both.yaml").string() + ":3: field 'after': cannot be "
                                                      "given with 'history'",
                       0),
            0u);
  EXPECT_EQ(refusal("lost.yaml"), (dir / "lost.yaml").string() + ":2: field 'after': " +
                                      (dir / "nowhere.yaml").string() +
                                      ": cannot read the scenario: No such file or directory");
}

using test::error_of;

// Found by tools/fuzz scenario: a mapping key that is itself a list escaped as a
// yaml-cpp exception instead of a ScenarioError.
TEST(Scenarios, AKeyThatIsAListIsRefusedWithItsLine) {
  EXPECT_EQ(error_of("duration: 5\nscene:\n  objects:\n    - {id: a, [0.4, 0]: 1}\n"),
            "bad.yaml:4: field 'object': expected a field name, not a list or mapping");
  EXPECT_EQ(error_of("duration: 5\n[a]: 1\n").rfind("bad.yaml:2: ", 0), 0u);
}

// "Lifted" takes a list of ids: all of them lifted, or `exactly` N of them ("pick up the blue
// circle or the red square": one).
TEST(Scenarios, ALiftedListTakesHowManyOfItExactly) {
  const std::string head =
      "duration: 1\nscene:\n  objects:\n"
      "    - {id: a, shape: box, size: [0.05, 0.05, 0.05], at: [0.45, 0]}\n"
      "    - {id: b, shape: box, size: [0.05, 0.05, 0.05], at: [0.45, 0.1]}\nexpect:\n";
  const Scenario ok = parse_scenario(head + "  - {lifted: [a, b], exactly: 1}\n", "ok.yaml");
  ASSERT_EQ(ok.expectations.size(), 1u);
  EXPECT_EQ(ok.expectations[0].objects, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(ok.expectations[0].exactly, 1u);
  EXPECT_EQ(error_of(head + "  - {lifted: [a, b], exactly: 3}\n"),
            "bad.yaml:7: field 'exactly': must be from 1 to 2, not 3");
  EXPECT_EQ(error_of(head + "  - {lifted: [a, b], exactly: 1.5}\n"),
            "bad.yaml:7: field 'exactly': expected a whole number");
  EXPECT_EQ(error_of(head + "  - {lifted: a, exactly: 1}\n"),
            "bad.yaml:7: field 'exactly': only a list of lifted ids takes it");
}

// Faults are read with their durations and joints; a joint fault must name a joint the
// robot senses, which is checked before the run starts.
TEST(Scenarios, AFaultNamesItsJointAndTheJointMustBeTheRobots) {
  const std::string head = "duration: 1\nevents:\n";
  EXPECT_EQ(error_of(head + "  - {at: 0.5, fault: {joint_nan: 0.5}}\n").rfind("bad.yaml:3: ", 0),
            0u);
  EXPECT_NE(error_of(head + "  - {at: 0.5, fault: {joint_nan: 0.5}}\n").find("'joint'"),
            std::string::npos);
  EXPECT_EQ(error_of(head + "  - {at: 0.5, fault: {force_spikes: 1, joint: elbow}}\n"),
            "bad.yaml:3: field 'joint': only a joint fault names a joint");
  EXPECT_EQ(error_of(head + "  - {at: 0.5, fault: {noise_burst: 0}}\n"),
            "bad.yaml:3: field 'noise_burst': must be more than 0 and at most 1 s, not 0");
  EXPECT_EQ(error_of(head + "  - {at: 0.5, fault: {sparks: 1}}\n").rfind("bad.yaml:3: ", 0), 0u);
  const Scenario ok = parse_scenario(
      head + "  - {at: 0.5, fault: {joint_frozen: 0.25, joint: elbow}}\n", "ok.yaml");
  ASSERT_EQ(ok.events.size(), 1u);
  EXPECT_EQ(ok.events[0].fault, FaultKind::JointFrozen);
  EXPECT_DOUBLE_EQ(ok.events[0].duration_s, 0.25);
  EXPECT_EQ(ok.events[0].joint, "elbow");
  const Scenario knee =
      parse_scenario(head + "  - {at: 0.5, fault: {joint_nan: 1, joint: knee}}\n", "knee.yaml");
  try {
    run_scenario(knee, model());
    ADD_FAILURE() << "a fault on a joint the robot does not have ran";
  } catch (const ScenarioError& e) {
    EXPECT_STREQ(e.what(),
                 "knee.yaml:3: field 'joint': no joint 'knee' in the arm, the hand or the neck of "
                 "trisk");
  }
}

// Two boxes placed at one spot would fly metres apart: refused before anything runs.
TEST(Scenarios, ObjectsPlacedInOneAnotherAreRefusedBeforeTheRun) {
  const Scenario s = parse_scenario(
      "duration: 1\nscene:\n  objects:\n"
      "    - {id: a, shape: box, size: [0.05, 0.05, 0.05], at: [0.45, 0]}\n"
      "    - {id: b, shape: box, size: [0.05, 0.05, 0.05], at: [0.46, 0]}\n",
      "stacked.yaml");
  try {
    run_scenario(s, model());
    ADD_FAILURE() << "two boxes in one another were taken";
  } catch (const ScenarioError& e) {
    EXPECT_STREQ(e.what(),
                 "stacked.yaml: field 'scene': objects 'a' and 'b' overlap by 40 mm where they are "
                 "placed (the physics would throw them apart)");
  }
}

// An event waiting for a behavior class the robot does not have could never fire: refused.
TEST(Scenarios, AnActiveTriggerNamingNoClassIsRefusedWithItsLine) {
  const Scenario s = parse_scenario(
      "duration: 1\nscene:\n  objects: []\nevents:\n"
      "  - {when: {active: CloseHnad}, say: \"Touch it.\"}\n",
      "typo.yaml");
  try {
    run_scenario(s, model(), with_behaviors());
    ADD_FAILURE() << "an event waiting for a class nobody has was taken";
  } catch (const ScenarioError& e) {
    EXPECT_STREQ(e.what(),
                 "typo.yaml:5: field 'active': no behavior class 'CloseHnad' in the robot, so the "
                 "event could never fire");
  }
  // The class spelt right runs.
  const Scenario right = parse_scenario(
      "duration: 0.1\nscene:\n  objects: []\nevents:\n"
      "  - {when: {active: CloseHand}, say: \"Touch it.\"}\n",
      "right.yaml");
  EXPECT_NO_THROW(run_scenario(right, model(), with_behaviors()));
}

// A run that ends while the arm is moving tears down cleanly: the processes cancelled with the
// engine stop the arm, which must still exist (the body outlives the engine; the sanitizer run
// catches a use after free here).
TEST(Scenarios, ARunEndingMidMotionCancelsItsProcessesWithTheBodyStillThere) {
  const Scenario s = parse_scenario(
      "duration: 5\n"
      "motivations: [collision, social]\n"
      "scene:\n"
      "  objects:\n"
      "    - {id: red, shape: box, size: [0.05, 0.05, 0.05], color: red, mass: 0.08, at: [0.45, "
      "0]}\n"
      "events:\n"
      "  - {at: 1.0, say: \"Touch the red block.\"}\n",
      "inline.yaml");
  RunOptions o = with_behaviors();
  bool ended = false;
  std::size_t after_end = 0;
  bool cancelled_action = false;
  OnRecord watch([&](const Traced& e) {
    if (ended) {
      ++after_end;
      const auto* f = std::get_if<events::ProcessFinished>(&e.event);
      cancelled_action |= f != nullptr && f->reason == "cancelled";
    }
    ended |= std::holds_alternative<events::ScenarioEnd>(e.event);
  });
  o.observers = {&watch};
  run_scenario(s, model(), o);
  EXPECT_TRUE(cancelled_action) << after_end << " records after the end";
}

// A scenario past a limit is refused before it runs, naming the file, line and limit;
// a run whose trace passes its limit stops with an error saying when.
TEST(Scenarios, LimitsRefuseTooBigAScenarioAndStopTooBigATrace) {
  ScenarioLimits small;
  small.max_objects = 2;
  small.max_events = 1;
  small.max_bytes = 400;
  const std::string three =
      "duration: 1\nscene:\n  objects:\n    - {id: a, shape: sphere, radius: 0.02, at: [0.4, 0]}\n "
      "   - {id: b, shape: sphere, radius: 0.02, at: [0.4, "
      "0.1]}\n    - {id: c, shape: sphere, radius: 0.02, at: [0.4, -0.1]}\n";
  try {
    parse_scenario(three, "big.yaml", small);
    ADD_FAILURE() << "three objects accepted";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()),
              "big.yaml:3: field 'objects': 3 objects in the scene and "
              "added by events, more than the limit of 2");
  }
  EXPECT_NO_THROW(parse_scenario(three, "big.yaml"));  // the default limit is 100
  EXPECT_THROW(parse_scenario("duration: 1\nevents:\n  - {at: 0.1, say: hi}\n  - {at: 0.2, say: "
                              "ho}\n",
                              "big.yaml", small),
               ScenarioError);
  const std::string padded = "duration: 1\n#" + std::string(500, 'x') + "\n";
  try {
    parse_scenario(padded, "big.yaml", small);
    ADD_FAILURE() << "a 500-byte file accepted under a 400-byte limit";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()),
              "big.yaml: 514 bytes, more than the limit of 400 for a scenario");
  }
  const Scenario s = load_scenario(kRoot + "/scenarios/checks/push-block.yaml");
  RunOptions o = with_behaviors();
  o.max_trace_bytes = 100'000;
  try {
    run_scenario(s, model(), o);
    ADD_FAILURE() << "the run passed its trace limit";
  } catch (const RunLimitError& e) {
    EXPECT_NE(std::string(e.what()).find("push-block.yaml: the trace passed the limit of 0 MB at "),
              std::string::npos)
        << e.what();
  }
}

TEST(Scenarios, MalformedScenarioNamesFileLineAndField) {
  EXPECT_EQ(error_of("name: x\n"), "bad.yaml:1: field 'duration': missing");
  EXPECT_EQ(error_of("duration: 5\nscene:\n  objects:\n    - {id: a, shape: box, size: [0.1, 0.1], "
                     "at: [0.4, 0]}\n"),
            "bad.yaml:4: field 'size': expected a list of 3 numbers");
  EXPECT_EQ(error_of("duration: 5\nscene:\n  objects:\n    - {id: a, shape: cone, at: [0.4, 0]}\n"),
            "bad.yaml:4: field 'shape': expected box, sphere, cylinder or apple, not 'cone'");
  EXPECT_EQ(error_of("duration: ten\n"),
            "bad.yaml:1: field 'duration': expected a number, not 'ten'");
  EXPECT_EQ(error_of("duration: 5\ncolour: red\n"),
            "bad.yaml:2: field 'colour': unknown field in scenario");
  EXPECT_EQ(error_of("duration: 5\nevents:\n  - {at: 1, push: {id: ghost, velocity: [1, 0, 0]}}\n"),
            "bad.yaml:3: field 'id': no object 'ghost' in the scene or added by an event");
  EXPECT_EQ(error_of("duration: 5\nexpect:\n  - {distance: [a, b]}\n"),
            "bad.yaml:3: field 'distance': needs max or min");
  EXPECT_EQ(error_of("duration: 5\nexpect: [{fly: a}]\n")
                .rfind("bad.yaml:2: field 'fly': unknown field", 0),
            0u);
  EXPECT_EQ(error_of("duration: 5\nrobot:\n  camera: {width: 320, rate: 500}\n"),
            "bad.yaml:3: field 'rate': must be from 0.1 to 100 frames a second, not 500");
  EXPECT_EQ(error_of("duration: 5\nrobot: {model: trisk, arms: 2}\n"),
            "bad.yaml:2: field 'arms': unknown field in robot");
  EXPECT_EQ(error_of("duration: 5\npick_up: carry\n"),
            "bad.yaml:2: field 'pick_up': expected hold or show, not 'carry'");
  EXPECT_EQ(error_of("duration: 5\nevents:\n  - {at: 1, say_audio: nowhere.wav}\n")
                .rfind("bad.yaml:3: field 'say_audio': no file ", 0),
            0u);
  EXPECT_EQ(error_of("duration: [5\n").rfind("bad.yaml:", 0), 0u)
      << "invalid YAML names the file too";
}

// Every number is checked when the scenario loads: finite (NaN and infinity name no size, time
// or rate), in the range the README's tables give, and events and expectations within the run.
TEST(Scenarios, NumbersOutsideTheirRangeAreRefusedAtLoadNamingTheField) {
  const std::string head = "duration: 5\nscene:\n  objects:\n    - ";
  const auto object = [&](const std::string& fields) {
    return error_of(head + "{id: a, " + fields + "}\n");
  };
  EXPECT_EQ(object("shape: box, size: [0.05, 0, 0.05], at: [0.4, 0]"),
            "bad.yaml:4: field 'size': each must be from 0.001 to 0.5 m, not 0");
  EXPECT_EQ(object("shape: box, size: [0.05, .nan, 0.05], at: [0.4, 0]"),
            "bad.yaml:4: field 'size': expected a finite number, not '.nan'");
  EXPECT_EQ(object("shape: box, size: [3, 3, 3], at: [0.4, 0]"),
            "bad.yaml:4: field 'size': each must be from 0.001 to 0.5 m, not 3");
  EXPECT_EQ(object("shape: sphere, radius: -0.02, at: [0.4, 0]"),
            "bad.yaml:4: field 'radius': must be from 0.001 to 0.25 m, not -0.02");
  EXPECT_EQ(object("shape: sphere, radius: 0.02, mass: 1e308, at: [0.4, 0]"),
            "bad.yaml:4: field 'mass': must be from 0.001 to 20 kg, not 1e308");
  // More than 0, but too small for the physics: its inertia underflows (a fuzzer's finding).
  EXPECT_EQ(object("shape: sphere, radius: 1e-300, at: [0.4, 0]"),
            "bad.yaml:4: field 'radius': must be from 0.001 to 0.25 m, not 1e-300");
  EXPECT_EQ(object("shape: sphere, radius: 0.02, yaw: .inf, at: [0.4, 0]"),
            "bad.yaml:4: field 'yaw': expected a finite number, not '.inf'");
  EXPECT_EQ(object("shape: sphere, radius: 0.02, at: [2.4, 0]"),
            "bad.yaml:4: field 'at': must be on the table: x from 0.15 to 0.85 m, y from -0.5 to "
            "0.5 m");
  EXPECT_EQ(object("shape: sphere, radius: 0.02, friction: -1, at: [0.4, 0]"),
            "bad.yaml:4: field 'friction': must be from 0 to 10, not -1");
  EXPECT_EQ(error_of("duration: .nan\n"),
            "bad.yaml:1: field 'duration': expected a finite number, not '.nan'");
  EXPECT_EQ(error_of("duration: 1e308\n"),
            "bad.yaml:1: field 'duration': must be more than 0 and at most 86400 s, not 1e308");
  EXPECT_EQ(error_of("duration: 5\nevents:\n  - {at: .nan, say: hi}\n"),
            "bad.yaml:3: field 'at': expected a finite number, not '.nan'");
  EXPECT_EQ(error_of("duration: 5\nevents:\n  - {at: 7, say: hi}\n"),
            "bad.yaml:3: field 'at': must be from 0 to 5 s (the run's duration), not 7");
  EXPECT_EQ(error_of("duration: 5\nrobot:\n  camera: {rate: 1e-300}\n"),
            "bad.yaml:3: field 'rate': must be from 0.1 to 100 frames a second, not 1e-300");
  EXPECT_EQ(error_of("duration: 5\nexpect:\n  - {said: hi, min: 3, max: 1}\n"),
            "bad.yaml:3: field 'min': is more than max: never met");
  EXPECT_EQ(error_of("duration: 5\nexpect:\n  - {schemas: [5, 1]}\n"),
            "bad.yaml:3: field 'schemas': expected [MIN, MAX], whole numbers, MIN at most MAX");
  EXPECT_EQ(error_of("duration: 5\nexpect:\n  - {within: -3, said: hi}\n"),
            "bad.yaml:3: field 'within': must be from 0 to 5 s (the run's duration), not -3");
}

// The file's shape is checked too: a scalar or a mapping where a list belongs, an entry doing
// two things (one would be dropped), a field given twice (YAML keeps the first) are refused.
TEST(Scenarios, AListThatIsNotOneAnEntryWithTwoKindsAndARepeatedFieldAreRefused) {
  EXPECT_EQ(error_of("duration: 5\nevents: 5\n"), "bad.yaml:2: field 'events': expected a list");
  EXPECT_EQ(error_of("duration: 5\nevents: {at: 1, say: hi}\n"),
            "bad.yaml:2: field 'events': expected a list");
  EXPECT_EQ(error_of("duration: 5\nscene:\n  objects: 7\n"),
            "bad.yaml:3: field 'objects': expected a list");
  EXPECT_EQ(error_of("duration: 5\nscene:\n  objects:\n    - {id: r, shape: sphere, radius: 0.02, "
                     "at: [0.4, 0]}\nevents:\n  - {at: 1, say: hi, remove_object: r}\n"),
            "bad.yaml:6: field 'remove_object': an event does one thing; 'say' is given too");
  EXPECT_EQ(error_of("duration: 5\nevents:\n  - {at: 1, fault: {noise_burst: 1, "
                     "camera_dropout: 1}}\n"),
            "bad.yaml:3: field 'noise_burst': a fault event injects one fault; 'camera_dropout' "
            "is given too");
  EXPECT_EQ(error_of("duration: 5\nexpect:\n  - {said: hi, schemas: [1, 2]}\n"),
            "bad.yaml:3: field 'schemas': an expectation checks one thing; 'said' is given too");
  EXPECT_EQ(error_of("duration: 5\nduration: 6\n"),
            "bad.yaml:2: field 'duration': given twice in one scenario");
}

// A `said:` pattern is compiled when the file loads (an error names its line), and matching is
// linear in the text: a pattern that backtracking matchers never finish on, over a long
// utterance, is answered at once (std::regex overflowed the stack on it).
TEST(Scenarios, ASaidPatternIsCheckedAtLoadAndMatchedWithoutBacktracking) {
  EXPECT_EQ(error_of("duration: 5\nexpect:\n  - {said: \"(okay\"}\n")
                .rfind("bad.yaml:3: field 'said': not a regular expression: missing )", 0),
            0u);
  const Scenario s = parse_scenario("duration: 5\nexpect:\n  - {said: \"(z|zz)+y\"}\n", "ok.yaml");
  ASSERT_EQ(s.expectations.size(), 1u);
  ASSERT_TRUE(s.expectations[0].said);
  EXPECT_FALSE(RE2::PartialMatch(std::string(20000, 'z'), *s.expectations[0].said));
  EXPECT_TRUE(RE2::PartialMatch(std::string(20000, 'z') + "y", *s.expectations[0].said));
}

TEST(Scenarios, RobotBlockSetsTheModelAndTheCamera) {
  const Scenario s = parse_scenario(
      "duration: 1\nrobot:\n  model: trisk\n  camera: {width: 160, height: 120, rate: 5, noise: "
      "0}\n",
      "inline.yaml");
  EXPECT_EQ(s.robot, "trisk");
  EXPECT_EQ(s.robot_line, 3);
  EXPECT_EQ(s.camera.width, 160);
  EXPECT_EQ(s.camera.height, 120);
  EXPECT_EQ(s.camera_rate_hz, 5);
  EXPECT_EQ(s.camera.pixel_noise, 0);
}

TEST(Scenarios, NarrativeShowsPlanChangesAndOutcomesOnly) {
  const std::vector<SchemaId> bind = {3};
  EXPECT_EQ(narrative(250,
                      events::PlanAttached{
                          .condition = 4, .pid = 9, .cls = "Lift", .bind = bind, .why = "planned"},
                      milliseconds(10)),
            R"([    2.50 s] plan.attached "condition":4,"pid":9,"class":"Lift","bind":[3],)"
            R"("p":0,"t_r":0,"k":0,"why":"planned")");
  EXPECT_EQ(narrative(3, events::SchemaCreated{.schema = 2, .type = "object", .label = "", .by = 1},
                      milliseconds(10))
                .value_or(""),
            R"([    0.03 s] schema.created "schema":2,"type":"object","label":"","by":1)");
  EXPECT_FALSE(narrative(3, events::ResourceGranted{.res = "arm", .pid = 6}, milliseconds(10)));
}

TEST(Scenarios, FailedExpectationReportsWhatWasSeenInstead) {
  const Scenario s = parse_scenario(
      "duration: 1\n"
      "scene:\n"
      "  objects:\n"
      "    - {id: a, shape: box, size: [0.05, 0.05, 0.05], mass: 0.1, at: [0.45, 0]}\n"
      "    - {id: b, shape: box, size: [0.05, 0.05, 0.05], mass: 0.1, at: [0.45, 0.3]}\n"
      "expect:\n"
      "  - {distance: [a, b], max: 0.1}\n"
      "  - {lifted: a}\n"
      "  - {said: \"(?i)okay\"}\n",
      "inline.yaml");
  const RunReport r = run_scenario(s, model());
  ASSERT_EQ(r.results.size(), 3u);
  EXPECT_FALSE(r.all_met());
  EXPECT_FALSE(r.results[0].met);
  EXPECT_EQ(r.results[0].observed, "distance 0.300 m at the end");
  EXPECT_FALSE(r.results[1].met);
  EXPECT_EQ(r.results[1].observed.rfind("highest 0.000 m above rest", 0), 0u)
      << r.results[1].observed;
  EXPECT_EQ(r.results[2].observed, "said nothing at the end");
}

}  // namespace
}  // namespace osm::sim
