// The wire between the HAL's two ROS ends — see wire.hpp. Compiled as C++17.
#include "hal/ros/wire.hpp"

#include <sstream>

namespace osm::hal::ros::wire {

// Calls the queue's callbacks as they come until `done` or `wait` has passed.
bool spin_until(::ros::CallbackQueue& queue, const std::function<bool()>& done, Wait wait) {
  const ::ros::WallTime deadline =
      ::ros::WallTime::now() + ::ros::WallDuration(static_cast<double>(wait.count()) / 1e3);
  while (!done()) {
    const ::ros::WallTime now = ::ros::WallTime::now();
    if (now >= deadline || !::ros::ok()) return false;
    queue.callAvailable(std::min(::ros::WallDuration(0.01), deadline - now));
  }
  return true;
}

// Waits until every publisher has a subscriber: a message published before is lost.
void wait_for_listeners(::ros::CallbackQueue& queue, const std::vector<::ros::Publisher*>& pubs,
                        Wait wait) {
  const auto listened = [&] {
    return std::all_of(pubs.begin(), pubs.end(),
                       [](const ::ros::Publisher* p) { return p->getNumSubscribers() > 0; });
  };
  if (spin_until(queue, listened, wait)) return;
  std::string silent;
  for (const ::ros::Publisher* p : pubs) {
    if (p->getNumSubscribers() == 0) silent += (silent.empty() ? "" : ", ") + p->getTopic();
  }
  throw RosError("nobody listens on " + silent + " within " + std::to_string(wait.count()) +
                 " ms (is the other end running, on the same master?)");
}

std::string encode(Tick t, std::initializer_list<long long> counts) {
  std::string s = std::to_string(t);
  for (long long c : counts) s += " " + std::to_string(c);
  return s;
}
Mark decode(const std::string& text) {
  std::istringstream in(text);
  Mark m;
  long long t = -1, c = 0;
  in >> t;
  m.tick = t;
  while (in >> c) m.counts.push_back(c);
  return m;
}
long long count(const Mark& m, std::size_t i) { return i < m.counts.size() ? m.counts[i] : 0; }

}  // namespace osm::hal::ros::wire
