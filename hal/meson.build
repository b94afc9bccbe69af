eigen = dependency('eigen3', include_type : 'system')
urdfdom = dependency('urdfdom', include_type : 'system')
# FCL's pkg-config file forces -std=c++11 after ours (DESIGN.md): take it through CMake.
fcl = dependency('fcl', method : 'cmake', include_type : 'system')

hal_lib = static_library('osm_hal',
  'arm.cpp',
  'collision_volumes.cpp',
  'hand.cpp',
  'kinematics.cpp',
  'trisk_body.cpp',
  include_directories : inc,
  dependencies : [eigen, urdfdom, fcl])

hal_dep = declare_dependency(link_with : hal_lib, include_directories : inc,
  dependencies : [engine_dep, eigen, urdfdom, fcl])
