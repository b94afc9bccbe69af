// What the ROS tests share (C++17 and C++20): a rosmaster of their own on 127.0.0.1 at a free
// port with a private ROS_HOME, started before a suite's tests and stopped (it alone) after.
#pragma once
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "tests/tools/osm_process.hpp"

namespace ros_test {

inline int free_port() {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t n = sizeof a;
  ::bind(s, reinterpret_cast<sockaddr*>(&a), n);
  ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &n);
  ::close(s);
  return ntohs(a.sin_port);
}

inline bool accepts(int port) {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const bool ok = ::connect(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  ::close(s);
  return ok;
}

// A process in a process group of its own, its output in `log`.
inline pid_t start(const std::vector<std::string>& argv, const std::string& log) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setpgid(0, 0);
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execvp(args[0], args.data());
    ::_exit(127);
  }
  ::setpgid(pid, pid);
  return pid;
}

class WithMaster : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    char home[] = "/tmp/osm-ros-home-XXXXXX";  // mkdtemp's template
    ros_home_ = ::mkdtemp(home);
    port_ = free_port();
    ::setenv("ROS_HOME", ros_home_.c_str(), 1);
    ::setenv("ROS_LOG_DIR", (ros_home_ + "/log").c_str(), 1);
    ::setenv("ROS_IP", "127.0.0.1", 1);
    ::unsetenv("ROS_HOSTNAME");
    ::setenv("ROS_MASTER_URI", ("http://127.0.0.1:" + std::to_string(port_)).c_str(), 1);
    master_ =
        start({"rosmaster", "--core", "-p", std::to_string(port_)}, ros_home_ + "/master.log");
    for (int i = 0; i < 400 && !accepts(port_); ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));  // until it listens, ≤ 20 s
    }
  }
  static void TearDownTestSuite() {
    ::kill(-master_, SIGTERM);
    int raw = 0;
    ::waitpid(master_, &raw, 0);
    std::error_code ec;
    std::filesystem::remove_all(ros_home_, ec);
  }
  void SetUp() override {
    ASSERT_TRUE(accepts(port_)) << osm_tools_test::slurp(ros_home_ + "/master.log");
  }

  static inline std::string ros_home_;
  static inline int port_ = 0;
  static inline pid_t master_ = -1;
};

}  // namespace ros_test
