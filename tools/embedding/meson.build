# The embedding example (docs/embedding.md), built here (run it with OSM_DATA_DIR naming the
# source tree, which is laid out as share/osm is); the tools suite also builds it against an
# installed osm.pc (tests/tools/embedding_test.cpp).
controller_exe = executable('controller', 'controller.cpp',
  dependencies : [sim_dep, behaviors_dep, data_dep])
# The same over ROS (docs/ros.md), against an osm sim-node --free-running (tests/hal/ros_test.cpp).
if ros_enabled
  ros_controller_exe = executable('ros_controller', 'ros_controller.cpp',
    dependencies : [ros_dep, behaviors_dep, data_dep])
endif
