behaviors_tests = {
  'mean_shift' : 'mean_shift_test.cpp',
  'perception' : 'perception_test.cpp',
  'segmenter' : 'segmenter_test.cpp',
  'shape' : 'shape_test.cpp',
  'language' : 'language_test.cpp',
  'touch' : 'touch_test.cpp',
  'hand' : 'hand_test.cpp',
  'declarations' : 'declarations_test.cpp',
  'understanding' : 'understanding_test.cpp',
  'referents' : 'referents_test.cpp',
}
foreach name, src : behaviors_tests
  exe = executable('behaviors_' + name + '_test', src,
    dependencies : [behaviors_dep, sim_dep, gtest],
    cpp_args : ['-DOSM_SOURCE_DIR="' + meson.project_source_root() + '"'])
  test(name, exe, suite : 'behaviors', protocol : 'gtest', timeout : 300)
endforeach
