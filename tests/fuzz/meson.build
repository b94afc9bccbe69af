# libFuzzer targets, built only with -Dfuzz=true and clang (tools/fuzz sets that up):
# each reads one kind of input the project loads, with its seed corpus in corpus/NAME.
fuzz_source = '-DOSM_SOURCE_DIR="' + meson.project_source_root() + '"'
foreach name, deps : {
    'parser' : [engine_dep], 'grammar' : [engine_dep], 'lexicon' : [engine_dep],
    'scenario' : [sim_dep], 'urdf' : [hal_dep], 'trace' : [sim_dep, engine_dep]}
  extra = name == 'trace' ? [meson.project_source_root() / 'tools/cli/trace_header.cpp', build_id] : []
  executable('fuzz_' + name, 'fuzz_' + name + '.cpp', extra, dependencies : deps,
    cpp_args : [fuzz_source, build_flavour, '-fsanitize=fuzzer'], link_args : ['-fsanitize=fuzzer'])
endforeach
