// A run recorded as a ROS 1 bag — see bag.hpp. Compiled as C++17.
#include "hal/ros/bag.hpp"

#include <rosbag/bag.h>
#include <rosgraph_msgs/Log.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <optional>
#include <set>
#include <vector>

#include "engine/base/partial_files.hpp"
#include "hal/ros/wire.hpp"

namespace osm::hal::ros {
namespace {

// A bag that could not be closed (its file takes no more writes: a full disk) would try again
// from its own destructor and throw there, which ends the process: it is kept, unclosed, until
// the process exits (reachable from here, so not a leak to LeakSanitizer).
void abandon(std::unique_ptr<rosbag::Bag> bag) {
  static auto* kept = new std::vector<rosbag::Bag*>;
  kept->push_back(bag.release());
}

}  // namespace

struct BagWriter::Impl {
  Impl(const RosTopics& t, const JointNames& j, SimTime tick, const BagOptions& o)
      : topics(t), joints(j), clock(tick), options(o) {
    if (o.image_rate_hz > 0) {
      image_every =
          static_cast<Tick>(std::llround(1e6 / o.image_rate_hz / static_cast<double>(tick)));
    }
  }

  // A message at tick `t`'s time (the bag's earliest time is 1 ns, not 0); RosError once the
  // file takes no more (nothing more is written after that).
  template <class M>
  void write(const std::string& topic, Tick t, const M& m) {
    if (failed) return;
    try {
      // A bag has no namespace: a relative name is the root's.
      bag->write(topic.front() == '/' ? topic : "/" + topic,
                 std::max(clock.stamp(t), ::ros::TIME_MIN), m);
    } catch (const rosbag::BagException& e) {
      failed = true;
      throw RosError(std::string("writing the bag failed: ") + e.what());
    }
  }
  void string(const std::string& topic, Tick t, const std::string& s) {
    write(topic, t, wire::text(s));
  }

  RosTopics topics;
  JointNames joints;
  wire::Clock clock;
  BagOptions options;
  Tick image_every = 0;  // ticks between recorded images at the most
  std::unique_ptr<rosbag::Bag> bag = std::make_unique<rosbag::Bag>();
  bool failed = false;        // a write failed
  std::string path, partial;  // the target; written first (none for a device: in place)
  std::optional<PartialFile> removed_on_signal;  // `partial`
  Tick last_frame = -1, last_image = -1;
  bool fixed_written = false;  // the fixed links' transforms, on tf_static
  std::set<int> shown;         // the schemas with a marker
  std::uint32_t logged = 0;
};

BagWriter::BagWriter(const std::string& path, const RosTopics& topics, const JointNames& joints,
                     SimTime tick, const BagOptions& options)
    : impl_(std::make_unique<Impl>(topics, joints, tick, options)) {
  // Like every output: into a file beside the target, renamed over it once written whole (a
  // device, e.g. /dev/null, is written in place).
  struct stat st {};
  const bool device = ::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode);
  impl_->path = path;
  if (!device) {
    impl_->partial = path + ".partial-" + std::to_string(::getpid());
    impl_->removed_on_signal.emplace(impl_->partial);
  }
  try {
    impl_->bag->open(device ? path : impl_->partial, rosbag::bagmode::Write);
    impl_->bag->setCompression(rosbag::compression::LZ4);
  } catch (const rosbag::BagException& e) {
    abandon(std::move(impl_->bag));  // opened, but its header not written: not closable
    if (!impl_->partial.empty()) std::remove(impl_->partial.c_str());
    throw RosError("cannot write the bag " + path + ": " + e.what());
  }
}

// Not closed: the bag is not whole, and the target is left as it was.
BagWriter::~BagWriter() {
  if (!impl_) return;
  if (impl_->bag) {
    try {
      impl_->bag->close();
    } catch (const rosbag::BagException&) {
      abandon(std::move(impl_->bag));
    }
  }
  if (!impl_->partial.empty()) std::remove(impl_->partial.c_str());  // (cleared once renamed)
}

void BagWriter::readings(Tick now, const SensorSnapshot& s, const std::vector<LinkTransform>& links,
                         const Intrinsics& camera) {
  Impl& i = *impl_;
  const ::ros::Time stamp = i.clock.stamp(now);
  i.write("tf", now, wire::transforms(stamp, links));
  if (!i.fixed_written) {
    i.write("tf_static", now, wire::transforms(stamp, links, /*fixed=*/true));
    i.fixed_written = true;
  }
  for (auto [topic, names, state] : {std::tuple{&i.topics.arm.state, &i.joints.arm, &s.arm},
                                     {&i.topics.hand.state, &i.joints.hand, &s.hand},
                                     {&i.topics.neck.state, &i.joints.neck, &s.neck}}) {
    i.write(*topic, now, wire::joint_state(stamp, *names, *state));
  }
  for (std::size_t f = 0; f < 3; ++f) {
    i.write(i.topics.fingertips[f].wrench, now,
            wire::wrench(stamp, i.topics.frame, s.fingertips[f]));
    i.write(i.topics.fingertips[f].contact, now,
            wire::contact(stamp, i.topics.frame, s.fingertips[f]));
  }
  if (s.frame.taken > i.last_frame && !s.frame.rgb.empty()) {
    const ::ros::Time taken = i.clock.stamp(s.frame.taken);
    i.last_frame = s.frame.taken;
    if (i.options.images == BagOptions::Images::None ||
        (i.last_image >= 0 && s.frame.taken - i.last_image < i.image_every)) {
      return;
    }
    if (i.options.images == BagOptions::Images::Raw) {
      i.write(i.topics.image, s.frame.taken, wire::image(taken, s.frame));
    } else {
      i.write(i.topics.image + "/compressed", s.frame.taken,
              wire::compressed_image(taken, s.frame, i.options.jpeg_quality));
    }
    i.write(i.topics.camera_info, s.frame.taken, wire::camera_info(taken, camera));
    i.last_image = s.frame.taken;
  }
}

void BagWriter::commands(Tick now, const Commands& c) {
  Impl& i = *impl_;
  for (auto [topic, names, command] : {std::tuple{&i.topics.arm.command, &i.joints.arm, &c.arm},
                                       {&i.topics.hand.command, &i.joints.hand, &c.hand},
                                       {&i.topics.neck.command, &i.joints.neck, &c.neck}}) {
    if (!command->target.empty()) {
      i.write(*topic, now, wire::trajectory(i.clock.stamp(now), *names, *command, i.clock));
    }
  }
}

void BagWriter::heard(Tick now, const std::string& text) {
  impl_->string(impl_->topics.heard, now, text);
}

void BagWriter::said(Tick now, const std::string& text) {
  impl_->string(impl_->topics.said, now, text);
}

void BagWriter::belief(Tick now, const std::vector<SchemaMarker>& schemas) {
  Impl& i = *impl_;
  const visualization_msgs::MarkerArray out =
      wire::markers(i.clock.stamp(now), i.topics.frame, schemas, i.shown);
  if (!out.markers.empty()) i.write(kBeliefTopic, now, out);
}

void BagWriter::log(Tick now, const std::string& name, const std::string& text, bool warn) {
  Impl& i = *impl_;
  rosgraph_msgs::Log m;
  m.header.seq = ++i.logged;
  m.header.stamp = i.clock.stamp(now);
  m.level = warn ? rosgraph_msgs::Log::WARN : rosgraph_msgs::Log::INFO;
  m.name = name;
  m.msg = text;
  i.write(kLogTopic, now, m);
}

void BagWriter::close() {
  Impl& i = *impl_;
  if (!i.bag) return;  // abandoned after a failed write
  try {
    i.bag->close();
  } catch (const rosbag::BagException& e) {
    abandon(std::move(i.bag));
    throw RosError(std::string("writing the bag failed: ") + e.what());
  }
  i.bag.reset();
  if (i.failed) throw RosError("writing the bag " + i.path + " failed");
  if (!i.partial.empty() && std::rename(i.partial.c_str(), i.path.c_str()) != 0) {
    throw RosError("cannot replace " + i.path + ": " + std::strerror(errno));
  }
  i.partial.clear();
}

}  // namespace osm::hal::ros
