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
  dependencies : [hal_dep, ode, yamlcpp, opencv],
  install : true)

sim_dep = declare_dependency(link_with : sim_lib, include_directories : inc,
  dependencies : [hal_dep, ode, yamlcpp, opencv])

# The embedding API (docs/embedding.md): headers under include/osm/sim.
install_headers(
  'devices.hpp',
  'fault.hpp',
  'hardware.hpp',
  'renderer.hpp',
  'scenario.hpp',
  'scenario_run.hpp',
  'scene.hpp',
  'trace_digest.hpp',
  'trisk.hpp',
  subdir : 'osm/sim')
# The robot's model, share/osm/sim/models/trisk.urdf.
install_data('models/trisk.urdf', install_dir : get_option('datadir') / 'osm/sim/models')
