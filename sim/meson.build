ode = dependency('ode', include_type : 'system')
yamlcpp = dependency('yaml-cpp', include_type : 'system')

sim_lib = static_library('osm_sim',
  'devices.cpp',
  'hardware.cpp',
  'scenario.cpp',
  'scenario_run.cpp',
  'renderer.cpp',
  'scene.cpp',
  'trace_digest.cpp',
  'trisk.cpp',
  include_directories : inc,
  dependencies : [hal_dep, ode, yamlcpp, opencv])

sim_dep = declare_dependency(link_with : sim_lib, include_directories : inc,
  dependencies : [hal_dep, ode, yamlcpp, opencv])
