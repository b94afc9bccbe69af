eigen = dependency('eigen3', include_type : 'system')
urdfdom = dependency('urdfdom', include_type : 'system')

hal_lib = static_library('osm_hal',
  'arm.cpp',
  'hand.cpp',
  'kinematics.cpp',
  include_directories : inc,
  dependencies : [eigen, urdfdom])

hal_dep = declare_dependency(link_with : hal_lib, include_directories : inc,
  dependencies : [engine_dep, eigen, urdfdom])
