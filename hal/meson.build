eigen = dependency('eigen3', include_type : 'system')
urdfdom = dependency('urdfdom', include_type : 'system')
# FCL's pkg-config file forces -std=c++11 after ours (docs/architecture.md "Design rules"): take it through CMake.
fcl = dependency('fcl', method : 'cmake', include_type : 'system')

hal_lib = static_library('osm_hal',
  'arm.cpp',
  'collision_volumes.cpp',
  'hand.cpp',
  'kinematics.cpp',
  'link_tree.cpp',
  'snapshot_body.cpp',
  'trisk_body.cpp',
  include_directories : inc,
  dependencies : [eigen, urdfdom, fcl],
  install : true)

hal_dep = declare_dependency(link_with : hal_lib, include_directories : inc,
  dependencies : [engine_dep, eigen, urdfdom, fcl])

# The embedding API (docs/embedding.md): headers under include/osm/hal.
install_headers(
  'arm.hpp',
  'camera_geometry.hpp',
  'collision_volumes.hpp',
  'command.hpp',
  'device_interfaces.hpp',
  'hand.hpp',
  'joint_reading.hpp',
  'kinematics.hpp',
  'link_transform.hpp',
  'link_tree.hpp',
  'robot.hpp',
  'sensor_readings.hpp',
  'snapshot.hpp',
  'snapshot_body.hpp',
  'trisk_body.hpp',
  'workcell.hpp',
  subdir : 'osm/hal')
subdir('speech')
subdir('ros')
