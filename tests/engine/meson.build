engine_tests = {
  'behavior' : 'behavior_test.cpp',
  'scheduler' : 'scheduler_test.cpp',
  'resources' : 'resources_test.cpp',
  'belief' : 'belief_test.cpp',
  'trace' : 'trace_test.cpp',
  'trace_reader' : 'trace_reader_test.cpp',
  'no_alloc' : 'no_alloc_test.cpp',
  'prediction' : 'prediction_test.cpp',
  'planning' : 'planning_test.cpp',
  'outcome_store' : 'outcome_store_test.cpp',
  'parser' : 'parser_test.cpp',
  'reference' : 'reference_test.cpp',
  'subsystems' : 'subsystems_test.cpp',
  'failure' : 'failure_test.cpp',
  'refusals' : 'refusals_test.cpp',
}
foreach name, src : engine_tests
  exe = executable('engine_' + name + '_test', src, dependencies : [engine_dep, gtest],
    cpp_args : ['-DOSM_SOURCE_DIR="' + meson.project_source_root() + '"'])
  test(name, exe, suite : 'engine', protocol : 'gtest', timeout : 120)
endforeach
