# The ROS topics of the Trisk's HAL (hal/ros, docs/ros.md). Rename them here, or give
# another file of this shape to `osm run --hal ros --topics FILE` and `osm sim-node --topics FILE`.
# Names without a leading / are in the node's namespace (ROS's relative names): at the root they
# are /trisk/…, under `__ns:=robot1` (or ROS_NAMESPACE=robot1) /robot1/trisk/…, so robots share
# a master. A name with a leading / is the same for every namespace.
frame: torso  # the frame fingertip wrenches and contact points are expressed in
arm:
  state: trisk/arm/joint_states  # sensor_msgs/JointState
  command: trisk/arm/command     # trajectory_msgs/JointTrajectory
hand:
  state: trisk/hand/joint_states
  command: trisk/hand/command
neck:
  state: trisk/neck/joint_states
  command: trisk/neck/command
camera:
  image: trisk/camera/image_raw  # sensor_msgs/Image, rgb8 or bgr8
  info: trisk/camera/camera_info # sensor_msgs/CameraInfo, plumb_bob
fingertips:                       # geometry_msgs/WrenchStamped and PointStamped, one per finger
  - {wrench: trisk/hand/finger_1/wrench, contact: trisk/hand/finger_1/contact}
  - {wrench: trisk/hand/finger_2/wrench, contact: trisk/hand/finger_2/contact}
  - {wrench: trisk/hand/finger_3/wrench, contact: trisk/hand/finger_3/contact}
speech:
  heard: trisk/speech/heard      # std_msgs/String: what the person said
  said: trisk/speech/said        # std_msgs/String: what the robot says
# Lockstep (reproducible runs): which readings make up a tick, and which commands answered it.
lockstep:
  sensed: osm/lockstep/sensed
  commanded: osm/lockstep/commanded
# The scenario harness only: its events and the simulator's ground truth for its checks.
scenario:
  control: osm/scenario/control
  world: osm/scenario/world
