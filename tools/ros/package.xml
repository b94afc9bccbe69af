<?xml version="1.0"?>
<!-- OSM as a ROS 1 package (docs/ros.md), so that `roslaunch osm trisk.launch` and rviz find
     its launch file and view. Installed as share/osm/package.xml; in the source tree this folder
     is the package (ROS_PACKAGE_PATH=tools/ros). -->
<package format="2">
  <name>osm</name>
  <version>0.1.0</version>
  <description>The Object Schema Model engine's simulated Trisk as a ROS 1 driver node</description>
  <maintainer email="maintainers@users.noreply.example">OSM maintainers</maintainer>
  <license>MIT</license>
  <exec_depend>roscpp</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>trajectory_msgs</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>rviz</exec_depend>
</package>
