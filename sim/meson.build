ode = dependency('ode', include_type : 'system')

sim_lib = static_library('osm_sim',
  'devices.cpp',
  'scene.cpp',
  'trisk.cpp',
  include_directories : inc,
  dependencies : [hal_dep, ode])

sim_dep = declare_dependency(link_with : sim_lib, include_directories : inc,
  dependencies : [hal_dep, ode])
