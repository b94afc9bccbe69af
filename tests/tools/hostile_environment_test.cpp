// A hostile environment (docs/reliability.md "A hostile environment"): what the user's machine
// does — devices, FIFOs, over-long names, folder loops, unreadable folders, descriptor limits,
// sizes no machine has — ends as a message and exit status 2, never a signal or a hang, and no
// input or earlier output is changed. Each test names the family it covers.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>

#include <filesystem>
#include <string>

#include "osm_process.hpp"

namespace {

using osm_tools_test::osm;
using osm_tools_test::Result;
using osm_tools_test::shell;
using osm_tools_test::slurp;
namespace fs = std::filesystem;

// A folder of its own under the test's temporary folder, emptied first.
std::string fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

// A scenario that runs in half a simulated second and passes.
constexpr const char* kQuickScenario =
    "duration: 0.5\nscene:\n  objects:\n    - {id: a, shape: sphere, radius: 0.03, at: [0.4, "
    "0]}\nexpect:\n  - {moved: a, max: 0.05}\n";

void expect_refused(const Result& r, const std::string& message) {
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find(message), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("terminate"), std::string::npos) << r.out;
}

// Devices and FIFOs as inputs: refused by kind at once — nothing waits for a writer or reads
// /dev/zero until memory runs out.
TEST(HostileEnvironment, DevicesAndFifosAsInputsAreRefusedByKind) {
  const std::string dir = fresh_dir("osm_hostile_fifo");
  const std::string fifo = dir + "/pipe.yaml";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  expect_refused(osm("run /dev/zero"),
                 "/dev/zero: cannot read the scenario: it is a character device");
  expect_refused(osm("run " + fifo), fifo + ": cannot read the scenario: it is a FIFO");
  expect_refused(osm("replay " + fifo), fifo + ": cannot read the trace: it is a FIFO");
  expect_refused(osm("token-test --items /dev/zero"), "/dev/zero: cannot read the items");
  expect_refused(osm("understand --items " + fifo), fifo + ": cannot read the items: it is a FIFO");
  expect_refused(osm("corpus /dev/zero"), "/dev/zero: cannot read the items");
  expect_refused(osm("run " + dir + "/folder.yaml/"), "cannot read the scenario");
}

// A scenario that names a FIFO as the run it comes after: refused with the line, not waited on.
TEST(HostileEnvironment, AFifoAsTheScenarioARunComesAfterIsRefusedWithTheLine) {
  const std::string dir = fresh_dir("osm_hostile_after");
  ASSERT_EQ(mkfifo((dir + "/first.yaml").c_str(), 0600), 0);
  const std::string second = osm_tools_test::write_temp("osm_hostile_after/second.yaml",
                                                        "after: first.yaml\nduration: 1\n");
  expect_refused(osm("run " + second), second + ":1: field 'after': ");
}

// A batch folder holding a FIFO, a link to itself named like a scenario and a link to its
// parent (which holds it): walked once, the FIFO skipped and said, the scenario run once.
TEST(HostileEnvironment, ABatchFolderWithAFifoAndALoopRunsEachScenarioOnce) {
  const std::string parent = fresh_dir("osm_hostile_batch");
  const std::string dir = parent + "/scenarios";
  fs::create_directory(dir);
  const std::string good = dir + "/good.yaml";
  osm_tools_test::write_temp("osm_hostile_batch/scenarios/good.yaml", kQuickScenario);
  ASSERT_EQ(mkfifo((dir + "/pipe.yaml").c_str(), 0600), 0);
  fs::create_directory_symlink(".", dir + "/loop.yaml");
  fs::create_directory_symlink("..", dir + "/up");
  const Result r = osm("run " + dir);
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("skipped " + dir + "/pipe.yaml: a FIFO, not a regular file"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("1 scenarios: 1 passed"), std::string::npos) << r.out;
  EXPECT_EQ(slurp(good), kQuickScenario);
}

// Names longer than the file system takes, and paths through a symlink loop: the system's
// reason, named with the path.
TEST(HostileEnvironment, OverlongNamesAndSymlinkLoopsAreMessages) {
  const std::string dir = fresh_dir("osm_hostile_names");
  const std::string long_name = dir + "/" + std::string(300, 'a') + ".yaml";
  expect_refused(osm("run " + long_name), "File name too long");
  expect_refused(osm("replay " + long_name), "File name too long");
  fs::create_symlink(dir + "/b", dir + "/a");
  fs::create_symlink(dir + "/a", dir + "/b");
  expect_refused(osm("run " + dir + "/a/x.yaml"), "Too many levels of symbolic links");
  expect_refused(osm("golden check " + dir + "/a"), "Too many levels of symbolic links");
}

// An unreadable folder in a batch is skipped and said. Root reads every folder, so as root
// (a CI container) there is nothing to test.
TEST(HostileEnvironment, AnUnreadableFolderInABatchIsSkippedAndSaid) {
  if (geteuid() == 0) GTEST_SKIP() << "running as root: every folder is readable";
  const std::string dir = fresh_dir("osm_hostile_unreadable");
  osm_tools_test::write_temp("osm_hostile_unreadable/good.yaml", kQuickScenario);
  fs::create_directory(dir + "/closed");
  chmod((dir + "/closed").c_str(), 0);
  const Result r = osm("run " + dir);
  chmod((dir + "/closed").c_str(), 0700);
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("skipped " + dir + "/closed: cannot open the folder"), std::string::npos)
      << r.out;
}

// Sizes no machine has, asked for on the command line: refused before anything is allocated.
TEST(HostileEnvironment, SizesNoMachineHasAreRefusedBeforeAllocating) {
  expect_refused(osm("bench tokens --camera 99999x99999"), "--camera takes WIDTHxHEIGHT");
  expect_refused(osm("bench tokens --camera -640x480"), "--camera takes WIDTHxHEIGHT");
  expect_refused(osm("bench tokens --camera 640x480x3"), "--camera takes WIDTHxHEIGHT");
  expect_refused(osm("soak --hours 1e9"), "--hours");
  expect_refused(osm("soak --every 1e-9"), "--every");
}

// An output folder that is a file: refused before the first item runs, the file unchanged.
TEST(HostileEnvironment, AReportFolderThatIsAFileIsRefusedBeforeRunning) {
  const std::string file = osm_tools_test::write_temp("osm_hostile_report", "keep me\n");
  const Result r = osm("token-test --parts I --report " + file);
  expect_refused(r, "--report: cannot make or write the folder " + file);
  EXPECT_EQ(r.out.find("[1/"), std::string::npos) << r.out;
  EXPECT_EQ(slurp(file), "keep me\n");
}

// Too few file descriptors for the workers asked for: fewer at once, said; each run that then
// cannot open a file says which — a message, not a signal.
TEST(HostileEnvironment, TooFewFileDescriptorsForTheWorkersIsAMessage) {
  const char* sanitize = std::getenv("OSM_SANITIZE");
  if (sanitize != nullptr && std::string(sanitize) != "none") {
    GTEST_SKIP() << "the sanitizers' runtime needs descriptors of its own (it reads "
                    "/proc/self/maps): under the limit it aborts the run, not osm";
  }
  const std::string dir = fresh_dir("osm_hostile_fds");
  for (int i = 0; i < 8; ++i) {
    osm_tools_test::write_temp("osm_hostile_fds/s" + std::to_string(i) + ".yaml", kQuickScenario);
  }
  const char* bin = std::getenv("OSM_BIN");
  ASSERT_NE(bin, nullptr);
  const Result r = shell("ulimit -n 12; " + std::string(bin) + " run " + dir + " --jobs 8");
  EXPECT_TRUE(r.status == 0 || r.status == 2) << r.out;
  EXPECT_NE(r.out.find("file descriptors allowed (ulimit -n): 2 at once, not 8"), std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find("terminate"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("SIG"), std::string::npos) << r.out;
  if (r.status == 2) {
    EXPECT_NE(r.out.find("Too many open files"), std::string::npos) << r.out;
  }
}

// A file-size limit below the trace's size: a write error with the system's reason, no signal,
// and nothing left behind.
TEST(HostileEnvironment, AFileSizeLimitIsAWriteErrorNotASignal) {
  const std::string dir = fresh_dir("osm_hostile_fsize");
  osm_tools_test::write_temp("osm_hostile_fsize/s.yaml", kQuickScenario);
  const char* bin = std::getenv("OSM_BIN");
  ASSERT_NE(bin, nullptr);
  const Result r = shell("ulimit -f 8; " + std::string(bin) + " run " + dir + "/s.yaml --trace " +
                         dir + "/trace.jsonl --quiet");
  expect_refused(r, "cannot write " + dir + "/trace.jsonl: File too large");
  for (const auto& e : fs::directory_iterator(dir)) {
    EXPECT_EQ(e.path().filename().string().find("trace.jsonl"), std::string::npos)
        << e.path() << " left behind";
  }
}

// An output reached through a symbolic link is written where the link points, with the mode
// the file had; the link stays a link.
TEST(HostileEnvironment, ALinkedOutputIsWrittenThroughTheLinkKeepingItsMode) {
  const std::string dir = fresh_dir("osm_hostile_link");
  const std::string scenario =
      osm_tools_test::write_temp("osm_hostile_link/s.yaml", kQuickScenario);
  const std::string target = osm_tools_test::write_temp("osm_hostile_link/kept.jsonl", "old\n");
  ASSERT_EQ(chmod(target.c_str(), 0640), 0);
  fs::create_symlink(target, dir + "/trace.jsonl");
  const Result r = osm("run " + scenario + " --trace " + dir + "/trace.jsonl --quiet");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(fs::is_symlink(dir + "/trace.jsonl"));
  EXPECT_NE(slurp(target), "old\n");
  EXPECT_EQ(fs::status(target).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
}

// An output over an input — the scenario, a store it names, another output — is refused before
// anything is written, and the input is unchanged.
TEST(HostileEnvironment, AnOutputOverAnInputOrAnotherOutputIsRefused) {
  const std::string dir = fresh_dir("osm_hostile_clash");
  const std::string scenario = osm_tools_test::write_temp(
      "osm_hostile_clash/s.yaml", std::string(kQuickScenario) + "history: store.sqlite\n");
  const std::string store = osm_tools_test::write_temp("osm_hostile_clash/store.sqlite", "x");
  expect_refused(osm("run " + scenario + " --trace " + store),
                 "--trace " + store + " is the outcome store store.sqlite");
  expect_refused(osm("run " + scenario + " --bag " + dir + "/./s.yaml"), "is the scenario file");
  expect_refused(osm("run " + scenario + " --trace " + dir + "/out --video " + dir + "/out"),
                 "--video " + dir + "/out is --trace's file too");
  EXPECT_EQ(slurp(store), "x");
  EXPECT_EQ(slurp(scenario), std::string(kQuickScenario) + "history: store.sqlite\n");
  EXPECT_FALSE(fs::exists(dir + "/out"));
}

// A signal mid-write (SIGINT, SIGTERM): the run ends by the signal, as it would have, and leaves
// no `PATH.partial-PID` beside its target, which keeps what it held.
TEST(HostileEnvironment, ASignalMidWriteLeavesNoPartialFile) {
  const std::string dir = fresh_dir("osm_hostile_signal");
  const std::string scenario = osm_tools_test::write_temp(
      "osm_hostile_signal/s.yaml",
      "duration: 600\nscene:\n  objects:\n    - {id: a, shape: sphere, radius: 0.03, at: [0.4, "
      "0]}\n");
  const std::string trace = osm_tools_test::write_temp("osm_hostile_signal/t.jsonl", "old\n");
  const char* bin = std::getenv("OSM_BIN");
  ASSERT_NE(bin, nullptr);
  for (const int signal : {SIGINT, SIGTERM}) {
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      execl(bin, "osm", "run", scenario.c_str(), "--trace", trace.c_str(), "--quiet", nullptr);
      _exit(127);
    }
    const std::string partial = trace + ".partial-" + std::to_string(pid);
    // (waits for the file, not for a time: the run writes it before its first tick)
    for (int tries = 0; tries < 2000 && !fs::exists(partial); ++tries) usleep(10000);
    ASSERT_TRUE(fs::exists(partial)) << "the run never began writing";
    kill(pid, signal);
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == signal) << status;
    EXPECT_FALSE(fs::exists(partial)) << partial << " left behind";
    EXPECT_EQ(slurp(trace), "old\n");
  }
}

// A bag onto a full disk, or past a file-size limit mid-run: a message, exit 2, the old file
// kept (a bag is written beside its target and renamed over it once whole).
TEST(HostileEnvironment, ABagThatCannotBeWrittenIsAMessageAndTheOldFileStays) {
  const std::string dir = fresh_dir("osm_hostile_bag");
  const std::string scenario = osm_tools_test::write_temp("osm_hostile_bag/s.yaml", kQuickScenario);
  const Result full = osm("run " + scenario + " --bag /dev/full --quiet");
  if (full.out.find("built without ROS") != std::string::npos) GTEST_SKIP() << full.out;
  expect_refused(full, "cannot write the bag /dev/full");
  const std::string bag = osm_tools_test::write_temp("osm_hostile_bag/run.bag", "old\n");
  const char* bin = std::getenv("OSM_BIN");
  ASSERT_NE(bin, nullptr);
  const Result limited = shell("ulimit -f 200; " + std::string(bin) + " run " + scenario +
                               " --bag " + bag + " --quiet");
  expect_refused(limited, "writing the bag failed");
  EXPECT_EQ(slurp(bag), "old\n");
  for (const auto& e : fs::directory_iterator(dir)) {
    EXPECT_EQ(e.path().filename().string().find(".partial"), std::string::npos) << e.path();
  }
}

// A video onto a full disk, or past a file-size limit: OpenCV's writer says nothing, so the video
// is read back before it counts — a message, exit 2, the old file kept, no temporary file left.
TEST(HostileEnvironment, AVideoThatCannotBeWrittenWholeIsAMessageAndTheOldFileStays) {
  const std::string dir = fresh_dir("osm_hostile_video");
  const std::string scenario = osm_tools_test::write_temp(  // 5 s: 50 frames, some 60 KB
      "osm_hostile_video/s.yaml",
      "duration: 5\nscene:\n  objects:\n    - {id: a, shape: sphere, radius: 0.03, at: [0.4, "
      "0]}\n");
  expect_refused(osm("run " + scenario + " --video /dev/full --quiet"),
                 "cannot write the video /dev/full");
  const std::string video = osm_tools_test::write_temp("osm_hostile_video/run.mp4", "old\n");
  const char* bin = std::getenv("OSM_BIN");
  ASSERT_NE(bin, nullptr);
  const Result limited = shell("ulimit -f 16; " + std::string(bin) + " run " + scenario +
                               " --video " + video + " --quiet");
  expect_refused(limited, "the video " + video);
  EXPECT_TRUE(slurp(video) == "old\n") << "the old file was changed";
  for (const auto& e : fs::directory_iterator(fs::temp_directory_path())) {
    EXPECT_EQ(e.path().filename().string().find("osm-video-"), std::string::npos) << e.path();
  }
  // And whole, it is a video: at the target, the temporary file gone.
  const Result whole = osm("run " + scenario + " --video " + video + " --quiet");
  EXPECT_EQ(whole.status, 0) << whole.out;
  EXPECT_GT(fs::file_size(video), 1000u);
}

// Limits whose byte counts would overflow (to 0, refusing every scenario) are refused as usage;
// a scenario named *.yml in a batch folder is said, not silently left out.
TEST(HostileEnvironment, OverflowingLimitsAreRefusedAndAYmlFileIsSaid) {
  const std::string dir = fresh_dir("osm_hostile_limits");
  const std::string scenario =
      osm_tools_test::write_temp("osm_hostile_limits/s.yaml", kQuickScenario);
  for (const char* option : {"--max-scenario-kb 18014398509481984", "--max-trace-mb 1e15"}) {
    const Result r = osm("run " + scenario + " --quiet " + option);
    EXPECT_EQ(r.status, 2) << option << "\n" << r.out;
    EXPECT_NE(r.out.find("must be from 1 to 1048576"), std::string::npos) << r.out;
  }
  EXPECT_EQ(osm("run " + scenario + " --quiet --max-scenario-kb 1048576").status, 0);
  osm_tools_test::write_temp("osm_hostile_limits/other.yml", kQuickScenario);
  const Result batch = osm("run " + dir);
  EXPECT_EQ(batch.status, 0) << batch.out;
  EXPECT_NE(batch.out.find("skipped " + dir + "/other.yml: scenarios are named *.yaml"),
            std::string::npos)
      << batch.out;
  EXPECT_NE(batch.out.find("1 scenarios: 1 passed"), std::string::npos) << batch.out;
}

}  // namespace
