osm_exe = executable('osm', 'main.cpp', 'demo.cpp', 'bench.cpp',
  dependencies : engine_dep,
  install : true)
