# The build a trace was made by: the source's git description, the build type and the compiler.
build_id = vcs_tag(command : ['git', '-C', meson.project_source_root(), 'describe', '--always',
    '--dirty'], fallback : meson.project_version(), input : 'build_id.hpp.in',
  output : 'build_id.hpp')
build_flavour = '-DOSM_BUILD_FLAVOUR="' + get_option('buildtype') + ' ' + cxx.get_id() + ' ' + cxx.version() + '"'
osm_exe = executable('osm', 'main.cpp', 'demo.cpp', 'run.cpp', 'bench.cpp', 'bench_scheduler.cpp',
  'bench_planner.cpp', 'bench_sim.cpp', 'bench_perception.cpp',
  'bench_scenario.cpp', 'bench_language.cpp', 'bench_tokens.cpp', 'bench_placement.cpp',
  'token_test.cpp', 'understand.cpp', 'scenario_setup.cpp', 'train.cpp', 'golden.cpp',
  'replay.cpp', 'trace_header.cpp', 'batch.cpp', 'scenario_files.cpp', 'soak.cpp', 'speech.cpp',
  'bench_speech.cpp', 'bench_trace.cpp', 'ros.cpp', 'bag.cpp', 'args.cpp', 'data.cpp', build_id,
  dependencies : [sim_dep, behaviors_dep, report_dep, speech_dep, sim_ros_dep,
    dependency('CLI11', include_type : 'system'),  # every subcommand's command line (args.hpp)
    dependency('nlohmann_json', include_type : 'system')],  # osm bench trace's comparison
  cpp_args : ['-DOSM_SOURCE_DIR="' + meson.project_source_root() + '"',
    build_flavour],
  install : true)
