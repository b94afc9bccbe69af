cli_test = executable('tools_cli_test', 'cli_test.cpp', dependencies : gtest,
  cpp_args : ['-DOSM_SOURCE_DIR="' + meson.project_source_root() + '"'])
test('cli', cli_test, suite : 'tools', protocol : 'gtest', depends : osm_exe,
  env : {'OSM_BIN' : osm_exe.full_path()}, timeout : 120)
scenario_tools_test = executable('tools_scenario_tools_test', 'scenario_tools_test.cpp',
  dependencies : gtest, cpp_args : ['-DOSM_SOURCE_DIR="' + meson.project_source_root() + '"'])
test('scenario_tools', scenario_tools_test, suite : 'tools', protocol : 'gtest', depends : osm_exe,
  env : {'OSM_BIN' : osm_exe.full_path()}, timeout : 900)
crash_safety_test = executable('tools_crash_safety_test', 'crash_safety_test.cpp',
  dependencies : gtest, cpp_args : ['-DOSM_SOURCE_DIR="' + meson.project_source_root() + '"'])
test('crash_safety', crash_safety_test, suite : 'tools', protocol : 'gtest', depends : osm_exe,
  env : {'OSM_BIN' : osm_exe.full_path()}, timeout : 900)
