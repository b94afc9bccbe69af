// Files written part way, removed when a signal ends the process — see partial_files.hpp.
#include "engine/base/partial_files.hpp"

#include <unistd.h>

#include <array>
#include <atomic>
#include <csignal>
#include <cstring>

namespace osm {
namespace {

constexpr std::size_t kSlots = 64, kPathMax = 4096;

struct Slot {
  std::atomic<bool> taken{false};  // claimed by a PartialFile
  std::atomic<bool> ready{false};  // its path written: the handler may read it
  std::array<char, kPathMax> path{};
};

std::array<Slot, kSlots> slots;

void remove_and_end(int signal) {
  for (Slot& s : slots) {
    if (s.ready.load()) ::unlink(s.path.data());
  }
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

}  // namespace

PartialFile::PartialFile(const std::string& path) {
  if (path.size() >= kPathMax) return;
  for (std::size_t i = 0; i < kSlots; ++i) {
    bool free = false;
    if (!slots[i].taken.compare_exchange_strong(free, true)) continue;
    std::memcpy(slots[i].path.data(), path.c_str(), path.size() + 1);
    slots[i].ready.store(true);
    slot_ = static_cast<int>(i);
    return;
  }
}

PartialFile::~PartialFile() {
  if (slot_ < 0) return;
  Slot& s = slots[static_cast<std::size_t>(slot_)];
  s.ready.store(false);
  s.taken.store(false);
}

void remove_partial_files_on_signals() {
  for (int signal : {SIGINT, SIGTERM, SIGHUP}) std::signal(signal, remove_and_end);
}

}  // namespace osm
