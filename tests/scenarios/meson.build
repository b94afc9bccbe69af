scenarios_test = executable('scenarios_test', 'scenarios_test.cpp', dependencies : [sim_dep, behaviors_dep, speech_dep, gtest],
  cpp_args : ['-DOSM_SOURCE_DIR="' + meson.project_source_root() + '"'])
# Three tests of one suite, so that the Token Test halves run beside the rest.
test('scenarios', scenarios_test, suite : 'scenarios', protocol : 'gtest', timeout : 1800,
  args : ['--gtest_filter=-*TokenTestHalf*'], priority : 10)
foreach half : sanitized ? ['0'] : ['0', '1']
  test('token_test_' + half, scenarios_test, suite : 'scenarios', protocol : 'gtest', timeout : 1800,
    args : ['--gtest_filter=*TokenTestHalf*/' + half])
endforeach
# The Token Test's Part V forms on random boards (a sample of what osm token-test gives).
token_test_forms_test = executable('token_test_forms_test', 'token_test_forms_test.cpp',
  dependencies : [sim_dep, behaviors_dep, gtest],
  cpp_args : ['-DOSM_SOURCE_DIR="' + meson.project_source_root() + '"'])
# (Sanitized: the forms the issue names — the conditional, "or", "except", "stop" — and bad input.)
test('token_test_forms', token_test_forms_test, suite : 'scenarios', protocol : 'gtest',
  timeout : 1800, priority : 5,
  args : sanitized ? ['--gtest_filter=*Conditional*:*Or*:*Except*:*Stop*:*UnknownWord*'] : [])
# The scenario format's fields for acts on objects: on, displaced, turned, on_table, still, idle.
scenario_fields_test = executable('scenario_fields_test', 'scenario_fields_test.cpp',
  dependencies : [sim_dep, behaviors_dep, gtest],
  cpp_args : ['-DOSM_SOURCE_DIR="' + meson.project_source_root() + '"'])
test('scenario_fields', scenario_fields_test, suite : 'scenarios', protocol : 'gtest',
  timeout : 600)
# Pushing, turning, piling and unpiling tokens on Token Test boards (the acts' fragments).
acts_test = executable('acts_test', 'acts_test.cpp',
  dependencies : [sim_dep, behaviors_dep, gtest],
  cpp_args : ['-DOSM_SOURCE_DIR="' + meson.project_source_root() + '"'])
# (Sanitized: the refusals and unpiling, not the push, turn and pile sweeps over directions,
# angles and boards.)
test('acts', acts_test, suite : 'scenarios', protocol : 'gtest', timeout : 1800,
  args : sanitized ? ['--gtest_filter=*OutOfReach*:*Circle*:*TopOfAStack*'] : [])
# What people say (scenarios/language/corpus.txt): every kind on random boards, and the
# behaviours any wording must keep. (Sanitized: the named behaviours, not the sample of kinds.)
language_corpus_test = executable('language_corpus_test', 'language_corpus_test.cpp',
  dependencies : [sim_dep, behaviors_dep, gtest],
  cpp_args : ['-DOSM_SOURCE_DIR="' + meson.project_source_root() + '"'])
test('language_corpus', language_corpus_test, suite : 'scenarios', protocol : 'gtest',
  timeout : 1800, priority : 5, args : sanitized ? ['--gtest_filter=Language.*'] : [])
