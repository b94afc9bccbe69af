cli_test = executable('tools_cli_test', 'cli_test.cpp', dependencies : gtest,
  cpp_args : ['-DOSM_SOURCE_DIR="' + meson.project_source_root() + '"'])
test('cli', cli_test, suite : 'tools', protocol : 'gtest', depends : osm_exe,
  env : {'OSM_BIN' : osm_exe.full_path()}, timeout : 600,
  # (Sanitized: not the language and placement benchmarks' runs, which only time code the
  # other suites run under the sanitizers.)
  args : sanitized ? ['--gtest_filter=-*LanguageBenchmark*:*PlacementBenchmark*'] : [])
scenario_tools_test = executable('tools_scenario_tools_test', 'scenario_tools_test.cpp',
  dependencies : gtest, cpp_args : ['-DOSM_SOURCE_DIR="' + meson.project_source_root() + '"'])
test('scenario_tools', scenario_tools_test, suite : 'tools', protocol : 'gtest', depends : osm_exe,
  env : {'OSM_BIN' : osm_exe.full_path()}, timeout : 900)
crash_safety_test = executable('tools_crash_safety_test', 'crash_safety_test.cpp',
  dependencies : gtest, cpp_args : ['-DOSM_SOURCE_DIR="' + meson.project_source_root() + '"'])
test('crash_safety', crash_safety_test, suite : 'tools', protocol : 'gtest', depends : osm_exe,
  env : {'OSM_BIN' : osm_exe.full_path()}, timeout : 900)
# Installs the build into a temporary destdir and builds the example controller against it.
embedding_test = executable('tools_embedding_test', 'embedding_test.cpp', dependencies : gtest,
  cpp_args : ['-DOSM_SOURCE_DIR="' + meson.project_source_root() + '"'])
test('embedding', embedding_test, suite : 'tools', protocol : 'gtest', timeout : 600,
  env : {'OSM_BUILD_DIR' : meson.project_build_root(), 'OSM_PREFIX' : get_option('prefix'),
    'OSM_LIBDIR' : get_option('libdir'), 'OSM_CXX' : ' '.join(cxx.cmd_array()),
    'OSM_SANITIZE' : get_option('b_sanitize')})
hostile_environment_test = executable('tools_hostile_environment_test',
  'hostile_environment_test.cpp', dependencies : gtest)
test('hostile_environment', hostile_environment_test, suite : 'tools', protocol : 'gtest',
  depends : osm_exe, timeout : 300,
  env : {'OSM_BIN' : osm_exe.full_path(), 'OSM_SANITIZE' : get_option('b_sanitize')})
