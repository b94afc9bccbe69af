hal_tests = {
  'camera_geometry' : 'camera_geometry_test.cpp',
  'collision_volumes' : 'collision_volumes_test.cpp',
  'kinematics' : 'kinematics_test.cpp',
  'link_tree' : 'link_tree_test.cpp',
  'no_alloc' : 'no_alloc_test.cpp',
  'readings' : 'readings_test.cpp',
}
foreach name, src : hal_tests
  exe = executable('hal_' + name + '_test', src, dependencies : [hal_dep, gtest],
    cpp_args : ['-DOSM_SOURCE_DIR="' + meson.project_source_root() + '"'])
  test(name, exe, suite : 'hal', protocol : 'gtest', timeout : 300)
endforeach
# The embedding seam against the simulator and the Trisk behaviors.
snapshot_body_test = executable('hal_snapshot_body_test', 'snapshot_body_test.cpp',
  dependencies : [sim_dep, behaviors_dep, gtest],
  cpp_args : ['-DOSM_SOURCE_DIR="' + meson.project_source_root() + '"'])
test('snapshot_body', snapshot_body_test, suite : 'hal', protocol : 'gtest', timeout : 600)
# Speech in and out from audio, when built with it.
if speech_enabled
  speech_test = executable('hal_speech_test', 'speech_test.cpp',
    dependencies : [speech_dep, sim_dep, gtest],
    cpp_args : ['-DOSM_SOURCE_DIR="' + meson.project_source_root() + '"'])
  # (Sanitized: the recognizer on one utterance, not the closed loop over the whole test.)
  test('speech', speech_test, suite : 'hal', protocol : 'gtest', timeout : 900,
    args : sanitized ? ['--gtest_filter=-SpeechClosedLoop.*'] : [])
endif
# The HAL over ROS, when built with it: a private rosmaster, osm run --hal ros and osm sim-node.
if ros_enabled
  ros_test = executable('hal_ros_test', 'ros_test.cpp', dependencies : [ros_dep, gtest],
    cpp_args : ['-DOSM_SOURCE_DIR="' + meson.project_source_root() + '"'])
  test('ros', ros_test, suite : 'hal', protocol : 'gtest',
    depends : [osm_exe, ros_controller_exe], timeout : 900,
    env : {'OSM_BIN' : osm_exe.full_path(), 'OSM_ROS_CONTROLLER' : ros_controller_exe.full_path(),
      'OSM_DATA_DIR' : meson.project_source_root()},
    # The sanitizer build leaves out roslaunch's run of the free-running node (the other
    # free-running tests run that code under it) to keep CI's time.
    args : sanitized ? ['--gtest_filter=-*Roslaunch*'] : [])
  # Drivers as plain roscpp nodes, so C++17 like the bridge.
  ros_bridge_test = executable('hal_ros_bridge_test', 'ros_bridge_test.cpp',
    dependencies : [ros_dep, gtest], override_options : ['cpp_std=c++17'],
    cpp_args : ['-DOSM_SOURCE_DIR="' + meson.project_source_root() + '"'])
  test('ros_bridge', ros_bridge_test, suite : 'hal', protocol : 'gtest', timeout : 120)
endif
