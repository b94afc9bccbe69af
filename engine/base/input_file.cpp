// Reading an input file whole, bounded — see input_file.hpp.
#include "engine/base/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace osm {
namespace {

// Closes the descriptor on every path out.
struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

[[noreturn]] void refuse(const std::string& path, const char* what, const std::string& why) {
  throw InputError(path + ": cannot read " + what + ": " + why);
}

}  // namespace

const char* file_kind(unsigned mode) {
  switch (mode & S_IFMT) {
    case S_IFREG: return "a regular file";
    case S_IFDIR: return "a folder";
    case S_IFCHR: return "a character device";
    case S_IFBLK: return "a block device";
    case S_IFIFO: return "a FIFO";
    case S_IFSOCK: return "a socket";
    case S_IFLNK: return "a symbolic link";
    default: return "not a regular file";
  }
}

std::string read_input(const std::string& path, std::size_t max_bytes, const char* what) {
  // O_NONBLOCK: opening a FIFO with no writer returns at once instead of waiting for one.
  const Descriptor file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
  if (file.fd < 0) refuse(path, what, std::strerror(errno));
  struct stat st {};
  if (::fstat(file.fd, &st) != 0) refuse(path, what, std::strerror(errno));
  if (!S_ISREG(st.st_mode)) {
    refuse(path, what, std::string("it is ") + file_kind(st.st_mode) + ", not a regular file");
  }
  const auto too_large = [&] {
    refuse(path, what,
           "more than the limit of " + std::to_string(max_bytes) + " bytes for " + what);
  };
  if (static_cast<unsigned long long>(st.st_size) > max_bytes) too_large();
  std::string text;
  text.resize(static_cast<std::size_t>(st.st_size));
  std::size_t have = 0;
  for (;;) {
    if (have == text.size()) {
      if (have > max_bytes) too_large();
      text.resize(have + 4096);  // a file that grew since fstat: read on, up to the limit
    }
    const ssize_t n = ::read(file.fd, text.data() + have, text.size() - have);
    if (n < 0) {
      if (errno == EINTR) continue;
      refuse(path, what, std::strerror(errno));
    }
    if (n == 0) break;
    have += static_cast<std::size_t>(n);
  }
  if (have > max_bytes) too_large();
  text.resize(have);
  return text;
}

}  // namespace osm
