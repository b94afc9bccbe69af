scene_test = executable('sim_scene_test', 'scene_test.cpp', dependencies : [sim_dep, gtest],
  cpp_args : ['-DOSM_SOURCE_DIR="' + meson.project_source_root() + '"'])
test('scene', scene_test, suite : 'sim', protocol : 'gtest', timeout : 600,
  env : {'OSM_SIM_TEST_BIN' : scene_test.full_path()})
