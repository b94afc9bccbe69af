<!-- The simulated Trisk free-running, as a robot's drivers run (osm sim-node), and rviz showing
     it (docs/ros.md):
       roslaunch osm trisk.launch scenario:=/path/to/scenario.yaml [ns:=robot1] [rviz:=false]
     Everything the node publishes is in its namespace; rviz's tf topics are remapped into it. -->
<launch>
  <arg name="scenario" doc="the scenario whose scene and timed events the node runs"/>
  <arg name="seconds" default="0" doc="how long it runs (0: the scenario's duration)"/>
  <arg name="ns" default="/" doc="the robot's namespace (two robots: robot1, robot2)"/>
  <arg name="rviz" default="true" doc="whether to start rviz with trisk.rviz"/>
  <arg name="osm" default="" doc="the osm program (default: the installed one, or osm on PATH)"/>
  <group ns="$(arg ns)">
    <node name="osm_sim" pkg="osm" type="sim_node" required="true" output="screen"
          args="--free-running $(arg scenario) --seconds $(arg seconds)">
      <env name="OSM" value="$(arg osm)"/>
    </node>
    <node if="$(arg rviz)" name="rviz" pkg="rviz" type="rviz" args="-d $(dirname)/trisk.rviz">
      <remap from="/tf" to="tf"/>
      <remap from="/tf_static" to="tf_static"/>
    </node>
  </group>
</launch>
