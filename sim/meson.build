ode = dependency('ode', include_type : 'system')
yamlcpp = dependency('yaml-cpp', include_type : 'system')
re2 = dependency('re2', include_type : 'system')

sim_lib = static_library('osm_sim',
  'board.cpp',
  'simulated_devices.cpp',
  'hardware.cpp',
  'judge.cpp',
  'scenario.cpp',
  'scenario_run.cpp',
  'scenario_world.cpp',
  'palette.cpp',
  'renderer.cpp',
  'scene.cpp',
  'scene_faces.cpp',
  'token_trial.cpp',
  'token_test.cpp',
  'trace_digest.cpp',
  'trisk.cpp',
  include_directories : inc,
  dependencies : [hal_dep, ode, yamlcpp, re2, opencv],
  install : true)

sim_dep = declare_dependency(link_with : sim_lib, include_directories : inc,
  dependencies : [hal_dep, ode, yamlcpp, re2, opencv])

# The embedding API (docs/embedding.md): headers under include/osm/sim.
install_headers(
  'board.hpp',
  'simulated_devices.hpp',
  'fault.hpp',
  'hardware.hpp',
  'judgement.hpp',
  'palette.hpp',
  'renderer.hpp',
  'scenario.hpp',
  'scenario_run.hpp',
  'scenario_world.hpp',
  'scene.hpp',
  'token_trial.hpp',
  'token_test.hpp',
  'trace_digest.hpp',
  'trisk.hpp',
  subdir : 'osm/sim')
# The robot's model, share/osm/sim/models/trisk.urdf.
install_data('models/trisk.urdf', install_dir : get_option('datadir') / 'osm/sim/models')

# The simulator node and a scenario's world in it, over ROS (hal/ros).
if ros_enabled
  sim_ros_lib = static_library('osm_sim_ros',
    'ros/protocol.cpp',
    'ros/remote_world.cpp',
    'ros/sim_node.cpp',
    include_directories : inc,
    dependencies : [sim_dep, ros_dep],
    install : true)
  sim_ros_dep = declare_dependency(link_with : sim_ros_lib, include_directories : inc,
    dependencies : [sim_dep, ros_dep])
  install_headers('ros/protocol.hpp', 'ros/remote_world.hpp', 'ros/sim_node.hpp',
    subdir : 'osm/sim/ros')
else
  sim_ros_dep = declare_dependency()
endif
