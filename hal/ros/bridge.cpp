// This process in the ROS graph, and the text link — see bridge.hpp. Compiled as C++17.
#include "hal/ros/wire.hpp"

#include <signal.h>

#include <deque>

namespace osm::hal::ros {

using namespace wire;  // what both ends share (wire.hpp)

// ——— Graph ———

Graph::Graph(const std::string& node, Wait wait, const std::vector<std::string>& remappings) {
  ::ros::M_string names;
  for (const std::string& r : remappings) {
    const std::size_t at = r.find(":=");
    if (at == std::string::npos || at == 0 || at + 2 == r.size()) {
      throw RosError("'" + r + "' is no ROS remapping (FROM:=TO)");
    }
    names[r.substr(0, at)] = r.substr(at + 2);
  }
  ::ros::init(names, node, ::ros::init_options::NoSigintHandler);
  const ::ros::WallTime deadline =
      ::ros::WallTime::now() + ::ros::WallDuration(static_cast<double>(wait.count()) / 1e3);
  while (!::ros::master::check()) {
    if (::ros::WallTime::now() >= deadline) {
      throw RosError("no ROS master answers at " + ::ros::master::getURI() +
                     " (start one with roscore, or set ROS_MASTER_URI)");
    }
    ::ros::WallDuration(0.05).sleep();
  }
  ::ros::start();
}

Graph::~Graph() { ::ros::shutdown(); }

bool Graph::running() { return ::ros::ok(); }

void Graph::set_param(const std::string& name, const std::string& value) {
  ::ros::param::set(name, value);
}

void Graph::shut_down_on_signals() {
  struct sigaction a {};
  a.sa_handler = [](int) { ::ros::requestShutdown(); };  // sets a flag roscpp's poll thread reads
  sigemptyset(&a.sa_mask);
  for (const int s : {SIGINT, SIGTERM, SIGHUP}) ::sigaction(s, &a, nullptr);
}

// ——— TextLink ———

struct TextLink::Impl {
  ::ros::CallbackQueue queue;
  ::ros::NodeHandle nh;
  ::ros::Publisher pub;
  ::ros::Subscriber sub;
  std::deque<std::string> received;
};

TextLink::TextLink(const std::string& send_topic, const std::string& receive_topic)
    : impl_(std::make_unique<Impl>()) {
  Impl& i = *impl_;
  i.nh.setCallbackQueue(&i.queue);
  i.pub = i.nh.advertise<std_msgs::String>(send_topic, kQueue);
  i.sub = listen<std_msgs::String>(i.nh, receive_topic, kQueue,
                                   [&i](const auto& m) { i.received.push_back(m.data); });
}

TextLink::~TextLink() = default;

void TextLink::send(const std::string& text, Wait wait) {
  wait_for_listeners(impl_->queue, {&impl_->pub}, wait);
  std_msgs::String m;
  m.data = text;
  impl_->pub.publish(m);
}

std::optional<std::string> TextLink::receive(Wait wait) {
  Impl& i = *impl_;
  if (!spin_until(
          i.queue, [&] { return !i.received.empty(); }, wait))
    return std::nullopt;
  std::string text = std::move(i.received.front());
  i.received.pop_front();
  return text;
}

}  // namespace osm::hal::ros
