// What the tools tests share: running the `osm` binary under test (OSM_BIN), or any command, as a
// process and collecting its output and exit status, and reading and writing temporary files.
#pragma once
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace osm_tools_test {

struct Result {
  int status;
  std::string out;
};

// A shell command, with stderr joined to stdout.
inline Result shell(const std::string& command_line) {
  const std::string command = command_line + " 2>&1";
  std::FILE* pipe = popen(command.c_str(), "r");
  Result r{-1, {}};
  if (pipe == nullptr) return r;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, pipe)) > 0;) r.out.append(buf, n);
  const int raw = pclose(pipe);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

// `osm ARGS` with stderr joined to stdout.
inline Result osm(const std::string& args) {
  const char* bin = std::getenv("OSM_BIN");
  EXPECT_NE(bin, nullptr) << "OSM_BIN names the osm binary under test";
  return shell(std::string(bin ? bin : "osm") + " " + args);
}

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

}  // namespace osm_tools_test
