// The engine's belief, live over ROS — see bridge.hpp. Compiled as C++17.
#include "hal/ros/wire.hpp"

namespace osm::hal::ros {

struct BeliefPublisher::Impl {
  Impl(const std::string& f, SimTime tick, Pace p) : frame(f), clock(tick), pace(p) {
    pub = nh.advertise<visualization_msgs::MarkerArray>("osm/belief", 10, /*latch=*/true);
  }
  std::string frame;
  wire::Clock clock;
  Pace pace;
  ::ros::NodeHandle nh;
  ::ros::Publisher pub;
  std::set<int> shown;
};

BeliefPublisher::BeliefPublisher(const std::string& frame, SimTime tick, Pace pace)
    : impl_(std::make_unique<Impl>(frame, tick, pace)) {}

BeliefPublisher::~BeliefPublisher() = default;

void BeliefPublisher::publish(Tick now, const std::vector<SchemaMarker>& schemas) {
  Impl& i = *impl_;
  const ::ros::Time stamp = i.pace == Pace::Lockstep ? i.clock.stamp(now) : ::ros::Time::now();
  const visualization_msgs::MarkerArray m = wire::markers(stamp, i.frame, schemas, i.shown);
  if (!m.markers.empty()) i.pub.publish(m);
}

}  // namespace osm::hal::ros
