scenarios_test = executable('scenarios_test', 'scenarios_test.cpp', dependencies : [sim_dep, behaviors_dep, gtest],
  cpp_args : ['-DOSM_SOURCE_DIR="' + meson.project_source_root() + '"'])
test('scenarios', scenarios_test, suite : 'scenarios', protocol : 'gtest', timeout : 1800)
