// Files written part way — an output's temporary file beside its target, a private copy of an
// outcome store — registered while they exist, so that a signal that ends the process (SIGINT,
// SIGTERM, SIGHUP) removes them before the signal's own action: an interrupted run leaves no
// `PATH.partial-PID` file and no temporary store behind. The registry is fixed slots and the
// removal only unlink(2), so it is safe inside a signal handler.
#pragma once
#include <string>

namespace osm {

// Registered for as long as it lives (a path longer than a slot, or past the slots, is not).
class PartialFile {
 public:
  explicit PartialFile(const std::string& path);
  ~PartialFile();
  PartialFile(const PartialFile&) = delete;
  PartialFile& operator=(const PartialFile&) = delete;

 private:
  int slot_ = -1;
};

// Handlers for SIGINT, SIGTERM and SIGHUP that remove every registered file, then end the
// process by the signal as it would have ended without them.
void remove_partial_files_on_signals();

}  // namespace osm
