sim_tests = {
  'board' : 'board_test.cpp',
  'scene' : 'scene_test.cpp',
  'body' : 'body_test.cpp',
  'camera' : 'camera_test.cpp',
  'faults' : 'faults_test.cpp',
  'token_test_items' : 'token_test_items_test.cpp',
  'include_graph' : 'include_graph_test.cpp',
  'grasp' : 'grasp_test.cpp',
  'strict_scenario' : 'strict_scenario_test.cpp',
}
foreach name, src : sim_tests
  exe = executable('sim_' + name + '_test', src, dependencies : [sim_dep, gtest],
    cpp_args : ['-DOSM_SOURCE_DIR="' + meson.project_source_root() + '"'])
  test(name, exe, suite : 'sim', protocol : 'gtest', timeout : 600,
    env : {'OSM_SIM_TEST_BIN' : exe.full_path()})
endforeach
# The scenario harness's messages over ROS (sim/ros), when built with it.
if ros_enabled
  ros_protocol_test = executable('sim_ros_protocol_test', 'ros_protocol_test.cpp',
    dependencies : [sim_ros_dep, gtest])
  test('ros_protocol', ros_protocol_test, suite : 'sim', protocol : 'gtest', timeout : 60)
endif
