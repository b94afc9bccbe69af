osm_exe = executable('osm', 'main.cpp', 'demo.cpp', 'run.cpp', 'bench.cpp', 'bench_scheduler.cpp',
  'bench_planner.cpp', 'bench_sim.cpp', 'bench_perception.cpp',
  'bench_scenario.cpp', 'bench_language.cpp', 'scenario_setup.cpp', 'train.cpp',
  dependencies : [sim_dep, behaviors_dep],
  cpp_args : ['-DOSM_MODEL_PATH="' + meson.project_source_root() / 'sim/models/trisk.urdf' + '"',
    '-DOSM_BEHAVIORS_DIR="' + meson.project_source_root() / 'behaviors' + '"'],
  install : true)
