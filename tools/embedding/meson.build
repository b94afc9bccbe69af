# The embedding example (docs/embedding.md), built here against the source tree's data; the
# tools suite also builds it against an installed osm.pc (tests/tools/embedding_test.cpp).
controller_exe = executable('controller', 'controller.cpp',
  dependencies : [sim_dep, behaviors_dep],
  cpp_args : ['-DOSM_DATA_DIR="' + meson.project_source_root() + '"'])
