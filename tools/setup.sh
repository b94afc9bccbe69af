#!/usr/bin/env bash
# The one place OSM's Debian packages are installed (README, .ci/run and every wrapper in tools/
# call it). Idempotent: it installs only what is missing, and runs `apt-get update` first when
# anything is. Needs root (or sudo) only when something is missing. `tools/setup.sh --fuzz` adds
# what tools/fuzz needs.
set -euo pipefail

packages=(
  # build
  meson ninja-build g++ pkg-config
  # the persistent outcome store; reading traces back
  libsqlite3-dev libsimdjson-dev
  # the body: robot model, kinematics, physics, collision volumes, scenarios, rendering
  liburdfdom-dev libeigen3-dev libode-dev libfcl-dev libccd-dev libyaml-cpp-dev libopencv-dev
  # the scenarios' `said:` patterns, matched in linear time (no backtracking)
  libre2-dev
  # speech in and out from audio (hal/speech): pocketsphinx with its US English model, espeak-ng
  libpocketsphinx-dev libsphinxbase-dev pocketsphinx-en-us libespeak-ng-dev espeak-ng-data
  # the HAL over ROS 1 (hal/ros, sim/ros): roscpp, the message packages, and rosmaster for its test
  libroscpp-dev libstd-msgs-dev libsensor-msgs-dev libgeometry-msgs-dev libtrajectory-msgs-dev
  libtf2-msgs-dev libros-rosgraph-msgs-dev libvisualization-msgs-dev python3-rosmaster
  # osm run --bag (Debian's rosbag library), and its Python reader for the bag's test
  librosbag-dev python3-rosbag python3-visualization-msgs python3-tf2-msgs python3-rosgraph-msgs
  # ROS's own tools, as docs/ros.md uses them: roscore (ros-core: rosmaster, rosout, roslaunch,
  # rostopic, rosnode, rosparam), a user's rospy scripts and `rostopic pub` of a trajectory,
  # robot_state_publisher, and rviz (with Xvfb, the ROS tests' virtual display; python3-pil
  # reads its screenshot and the bags' JPEG images)
  ros-core python3-rostopic python3-rosnode python3-rosparam python3-roslaunch python3-rospy
  python3-sensor-msgs python3-trajectory-msgs ros-robot-state-publisher rviz xvfb python3-pil
  # words the lexicon lacks, related to words it has (behaviors/related_words.hpp)
  wordnet-dev wordnet-base
  # the command line's parser (tools/cli/args.hpp); the JSON library osm bench trace compares
  # the trace writer with
  libcli11-dev nlohmann-json3-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # the scenario report's browser test (osm run --report), headless
  chromium
)

# tools/fuzz also needs clang and its libFuzzer runtime.
if [[ "${1:-}" == "--fuzz" ]]; then
  packages+=(clang libclang-rt-14-dev)
fi

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done

if ((${#missing[@]} == 0)); then
  exit 0
fi

echo "setup: installing ${missing[*]}" >&2
sudo=()
if ((EUID != 0)); then
  command -v sudo >/dev/null || { echo "setup: need root to install ${missing[*]}" >&2; exit 2; }
  sudo=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -qq
"${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
