// thesis §3.2.3, §3.4.2: resources (motor control, the planner, a dedicated visual tracker) are
// named and exclusive. Each tick the Arbiter gives them out by priority score:
//
//  - Contenders are taken in order of effective priority (priority, plus a small bonus for a
//    process that held its resources at the last arbitration, against dithering), ties going to
//    the lower process id. A contender wins all of its resources if all are still free, or none:
//    a process runs only while it holds every resource it needs.
//  - A process with priority 0 has no support from any motivation and wins nothing.
//
// Arbitration allocates nothing in steady state: its buffers keep their capacity.
#pragma once
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "engine/base/ids.hpp"

namespace osm {

struct Process;

class ResourceTable {
 public:
  ResourceId intern(std::string_view name);
  const std::string& name(ResourceId id) const { return names_.at(id); }
  std::size_t size() const { return names_.size(); }

 private:
  std::vector<std::string> names_;
  std::map<std::string, ResourceId, std::less<>> ids_;
};

class Arbiter {
 public:
  struct Change {
    Process* process;
    bool gained;  // true: won its resources; false: lost them
  };

  explicit Arbiter(double holder_bonus) : holder_bonus_(holder_bonus) {}

  // Decides this tick's holders among `contenders` (live processes that need resources), sets
  // each one's `holds_resources`, and returns the processes whose holding changed, in process
  // id order. The returned span is valid until the next call.
  std::span<const Change> arbitrate(std::span<Process* const> contenders,
                                    std::size_t resource_count);

  // Frees a finished process's resources at once, so that they go out at the next arbitration.
  void release(const Process& p);

  ProcessId holder(ResourceId r) const { return r < holders_.size() ? holders_[r] : kNoProcess; }
  double holder_bonus() const { return holder_bonus_; }

 private:
  struct Bid {
    double priority;
    ProcessId id;
    Process* process;
  };

  double holder_bonus_;
  std::vector<Bid> bids_;
  std::vector<ProcessId> holders_;
  std::vector<Change> changes_;
};

}  // namespace osm
