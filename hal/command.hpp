// Every command to the body reports its progress: running, then succeeded or failed with a
// reason (thesis §4.4: "completion and failure of every command are observable").
#pragma once
#include <cstdint>
#include <string>

namespace osm::hal {

enum class CommandStatus : std::uint8_t { Idle, Running, Succeeded, Failed };

struct CommandState {
  std::uint64_t id = 0;  // increases with every command
  CommandStatus status = CommandStatus::Idle;
  std::string reason;  // why it failed

  bool running() const { return status == CommandStatus::Running; }
  bool done() const { return status == CommandStatus::Succeeded; }
  bool failed() const { return status == CommandStatus::Failed; }
};

}  // namespace osm::hal
