# OSM — a C++20 engine for the Object Schema Model (see README.md, docs/architecture.md).
project('osm', 'cpp',
  version : '0.1.0',
  meson_version : '>= 1.0',
  default_options : ['cpp_std=c++20', 'warning_level=3', 'buildtype=debug',
    # osm.pc names its prefix relative to itself, so a staged (--destdir) or moved install works
    # through PKG_CONFIG_PATH.
    'pkgconfig.relocatable=true'])

cxx = meson.get_compiler('cpp')

# Symmetric transfer between coroutines only runs in constant stack space when sibling calls
# are optimized, which Meson's default -O0 does not do (docs/architecture.md "Design rules").
add_project_arguments('-foptimize-sibling-calls', language : 'cpp')
if get_option('b_sanitize').contains('address') and cxx.get_id() == 'gcc'
  add_project_arguments('--param=asan-stack=0', language : 'cpp')
endif
# UBSan without its `null` and `alignment` checks: they instrument every member access and
# reference binding and made the sanitizer build's files take two to three times as long to
# compile (behaviors/meaning.cpp: 21 s, 7.4 s without); a null dereference still faults and AddressSanitizer reports it with
# its stack, and x86-64 reads unaligned data (docs/reliability.md "Sanitizers").
if get_option('b_sanitize').contains('undefined')
  add_project_arguments('-fno-sanitize=alignment,null', language : 'cpp')
endif
# libFuzzer targets (tests/fuzz, tools/fuzz): clang, with coverage in everything they link.
if get_option('fuzz')
  if cxx.get_id() != 'clang'
    error('-Dfuzz=true needs clang (CXX=clang++); tools/fuzz sets up such a build')
  endif
  # (With AddressSanitizer only: clang 14 cannot emit coverage for coroutines built with
  # UndefinedBehaviorSanitizer too — "Cannot represent a difference across sections"; the gcc
  # ASan+UBSan build of tools/test covers UBSan.)
  add_project_arguments('-fsanitize=fuzzer-no-link', language : 'cpp')
endif
# Never -ffast-math: traces must be bit-reproducible.
# The sanitizer build runs the unit suites whole and a sample of the long closed-loop and
# scenario tests (they find memory errors in the same code the sample runs; their full sweeps
# run in the plain build): tests/*/meson.build choose the sample with `sanitized`.
sanitized = get_option('b_sanitize') != 'none'

inc = include_directories('.')

gtest = dependency('gtest', main : true, include_type : 'system')
# The camera's pixels: rendered by sim/, seen by behaviors/.
opencv = dependency('opencv4', include_type : 'system')

subdir('engine')
subdir('hal')
subdir('behaviors')
subdir('sim')

# The embedding API (docs/embedding.md): `meson install` puts the four libraries, their headers
# (include/osm), the behaviors' models and the robot's URDF (share/osm) and osm.pc in place.
# The libraries are static, so their dependencies are public. The flags are spelled out: given
# the library objects, Meson would add FCL's CMake link paths and -isystem/usr/include; and
# FCL's own pkg-config file would force -std=c++11 on its users.
# With speech, libosm_speech (hal/speech) and its two libraries come too; with WordNet, its
# library; with ROS, hal/ros's and sim/ros's libraries and roscpp with the message packages.
import('pkgconfig').generate(
  name : 'osm',
  description : 'The Object Schema Model engine, the Trisk behaviors, the HAL and the simulator',
  libraries : ['-L${libdir}', '-Wl,-rpath,${libdir}', '-losm_data'] + (speech_enabled ? ['-losm_speech'] : []) +
    (ros_enabled ? ['-losm_sim_ros'] : []) + ['-losm_sim', '-losm_behaviors'] +
    (ros_enabled ? ['-losm_ros', '-losm_ros_bridge'] : []) + ['-losm_hal',
    '-losm_engine_planning', '-losm_engine_core', '-losm_engine_belief', '-losm_engine_trace',
    '-losm_engine_language', '-losm_engine_base',
    '-lfcl', '-lccd'] + (wordnet_enabled ? ['-lwordnet'] : []) + (ros_enabled ? ['-lrosbag_storage', '-lclass_loader',
    '-lconsole_bridge', '-lboost_filesystem'] : []),
  requires : ['eigen3', 'opencv4', 'sqlite3', 'simdjson', 'ode', 'yaml-cpp', 're2', 'urdfdom'] +
    (speech_enabled ? ['pocketsphinx', 'sphinxbase', 'espeak-ng'] : []) +
    (ros_enabled ? ros_names : []),
  subdirs : 'osm',
  # OpenCV's headers (which ours include) as system headers: their deprecation warnings are not
  # the user's to see in a -Wall -Wextra build (with -isystem given, GCC ignores the same -I).
  extra_cflags : ['-isystem', opencv.get_variable(pkgconfig : 'includedir')],
  variables : ['pkgdatadir=${prefix}/' + get_option('datadir') / 'osm'])

subdir('tools')
subdir('tests')
