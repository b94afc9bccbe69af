// The embedding API as a user gets it (docs/embedding.md): `meson install` puts headers, the
// libraries, the data and osm.pc in place; the example controller compiles against the installed
// osm.pc alone, runs the engine at 100 Hz on the wall clock over the simulated hardware, hears
// its request and sees both blocks; the controller the docs show is that very file; and the
// installed osm runs from the installed data.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "osm_process.hpp"

namespace {

using osm_tools_test::shell;
using osm_tools_test::slurp;

std::string env(const char* name) {
  const char* v = std::getenv(name);
  EXPECT_NE(v, nullptr) << name << " is set by tests/tools/meson.build";
  return v ? v : "";
}

const std::string kSource = OSM_SOURCE_DIR;

// The build installed into a fresh destdir under the temporary folder; its prefix there.
std::filesystem::path install_into(const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path root = fs::path(::testing::TempDir()) / name;
  fs::remove_all(root);
  const auto install = shell("meson install -C '" + env("OSM_BUILD_DIR") + "' --destdir '" +
                             root.string() + "' --no-rebuild --quiet");
  EXPECT_EQ(install.status, 0) << install.out;
  return root / fs::path(env("OSM_PREFIX")).relative_path();
}

TEST(Embedding, TheDocsShowTheExampleControllerWhichIsUnderFiftyLines) {
  const std::string controller = slurp(kSource + "/tools/embedding/controller.cpp");
  ASSERT_FALSE(controller.empty());
  EXPECT_LT(std::count(controller.begin(), controller.end(), '\n'), 50);
  EXPECT_NE(slurp(kSource + "/docs/embedding.md").find("```cpp\n" + controller + "```"),
            std::string::npos)
      << "docs/embedding.md shows tools/embedding/controller.cpp verbatim";
}

// The install moved to another folder: the controller built against it (its osm.pc, through
// PKG_CONFIG_PATH) finds the moved data beside the moved library, with no variable set.
TEST(Embedding, TheControllerBuildsAgainstAMovedInstallAndRunsWithNoVariableSet) {
  namespace fs = std::filesystem;
  const fs::path root = fs::path(::testing::TempDir()) / "osm-install";
  const fs::path staged = install_into("osm-install-staged");
  ASSERT_FALSE(HasFailure());
  const fs::path prefix = root / "moved";
  fs::remove_all(root);
  fs::create_directories(root);
  fs::rename(staged, prefix);

  // osm.pc names its prefix relative to itself: the staged tree works through PKG_CONFIG_PATH.
  const fs::path pcdir = prefix / env("OSM_LIBDIR") / "pkgconfig";
  const std::string text = slurp((pcdir / "osm.pc").string());
  EXPECT_TRUE(text.starts_with("prefix=${pcfiledir}/")) << text;
  const std::string pkg_path = "PKG_CONFIG_PATH='" + pcdir.string() + "' ";
  const std::string pkg = pkg_path + "pkg-config ";

  const auto data = shell(pkg + "--variable=pkgdatadir osm");
  ASSERT_EQ(data.status, 0) << data.out;
  const std::string datadir = fs::canonical(data.out.substr(0, data.out.find('\n'))).string();
  EXPECT_EQ(datadir, fs::canonical(prefix / "share/osm").string());
  for (const char* f : {"/behaviors/vision/colors.train", "/behaviors/language/grammar.cfg",
                        "/sim/models/trisk.urdf"}) {
    EXPECT_TRUE(fs::exists(datadir + f)) << datadir + f;
  }
  EXPECT_TRUE(fs::exists(prefix / "include/osm/hal/snapshot_body.hpp"));

  // The compile line exactly as docs/embedding.md shows it, warnings on.
  const std::string docs = slurp(kSource + "/docs/embedding.md");
  const std::size_t at = docs.find("\nc++ -std=c++20 ");
  ASSERT_NE(at, std::string::npos) << "docs/embedding.md shows the compile line";
  std::string line = docs.substr(at + 1, docs.find('\n', at + 1) - at - 1);
  const std::string sanitize = env("OSM_SANITIZE");
  const std::string exe = (root / "controller").string();
  line.replace(0, 3, env("OSM_CXX") + (sanitize == "none" ? "" : " -fsanitize=" + sanitize));
  line.replace(line.find("my_controller.cpp"), 17,
               "'" + kSource + "/tools/embedding/controller.cpp'");
  line.replace(line.find("pkg-config "), 11, pkg);
  line.replace(line.rfind("my_controller"), 13, "'" + exe + "'");
  const auto build = shell(line);
  ASSERT_EQ(build.status, 0) << line << "\n" << build.out;
  EXPECT_EQ(build.out.find("warning:"), std::string::npos) << "OSM's headers warned:\n"
                                                           << build.out;

  // Eight seconds of wall clock; what it prints depends on the ticks, never on the clock.
  const auto run = shell("env -u OSM_DATA_DIR '" + exe + "' 8 'touch the green block'");
  ASSERT_EQ(run.status, 0) << run.out;
  EXPECT_NE(run.out.find("s: okay\n"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("800 ticks at 100 Hz"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("the red block;"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("the green block;"), std::string::npos) << run.out;

  // Without its robot model: a clear error naming the file, exit 2 (never `terminate`).
  const fs::path model = prefix / "share/osm/sim/models/trisk.urdf";
  ASSERT_TRUE(fs::remove(model));
  const auto without = shell("env -u OSM_DATA_DIR '" + exe + "' 1");
  EXPECT_EQ(without.status, 2) << without.out;
  EXPECT_NE(without.out.find(fs::canonical(model.parent_path()).string() + "/trisk.urdf"),
            std::string::npos)
      << without.out;
  EXPECT_EQ(without.out.find("terminate"), std::string::npos) << without.out;
  // No data beside it at all (and none where it was configured to be installed): every folder
  // tried is named.
  fs::remove_all(prefix / "share/osm");
  const auto nothing = shell("env -u OSM_DATA_DIR '" + exe + "' 1");
  EXPECT_EQ(nothing.status, 2) << nothing.out;
  EXPECT_NE(nothing.out.find("no OSM data (behaviors/ and sim/models/) in "), std::string::npos)
      << nothing.out;
  EXPECT_NE(nothing.out.find(" " + fs::canonical(prefix).string() + "/share/osm, "),
            std::string::npos)
      << nothing.out;
  EXPECT_NE(nothing.out.find("and OSM_DATA_DIR is not set"), std::string::npos) << nothing.out;
}

// The installed `osm` reads the installed data (PREFIX/share/osm), not the source tree's.
TEST(Embedding, TheInstalledOsmRunsAScenarioFromTheInstalledData) {
  namespace fs = std::filesystem;
  const fs::path prefix = install_into("osm-install-cli");
  ASSERT_FALSE(HasFailure());
  const std::string osm = "'" + (prefix / "bin/osm").string() + "' run '" + kSource +
                          "/scenarios/token_test/touch_two.yaml' --quiet";
  const auto run = shell(osm);
  EXPECT_EQ(run.status, 0) << run.out;
  EXPECT_NE(run.out.find("4 of 4 expectations met"), std::string::npos) << run.out;

  const fs::path colors = prefix / "share/osm/behaviors/vision/colors.train";
  ASSERT_TRUE(fs::remove(colors));
  const auto without = shell(osm);
  EXPECT_EQ(without.status, 2) << without.out;
  EXPECT_NE(without.out.find(colors.string() + ": cannot read the colour training file"),
            std::string::npos)
      << without.out;
}

}  // namespace
