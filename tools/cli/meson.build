osm_exe = executable('osm', 'main.cpp', 'demo.cpp', 'bench.cpp', 'bench_scheduler.cpp',
  'bench_planner.cpp',
  dependencies : engine_dep,
  install : true)
