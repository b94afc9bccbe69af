# The embedding example (docs/embedding.md), built here against the source tree's data; the
# tools suite also builds it against an installed osm.pc (tests/tools/embedding_test.cpp).
controller_exe = executable('controller', 'controller.cpp',
  dependencies : [sim_dep, behaviors_dep],
  cpp_args : ['-DOSM_DATA_DIR="' + meson.project_source_root() + '"'])
# The same over ROS (docs/ros.md), against an osm sim-node --free-running (tests/hal/ros_test.cpp).
if ros_enabled
  ros_controller_exe = executable('ros_controller', 'ros_controller.cpp',
    dependencies : [ros_dep, behaviors_dep],
    cpp_args : ['-DOSM_DATA_DIR="' + meson.project_source_root() + '"'])
endif
