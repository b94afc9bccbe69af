# Speech in and out from audio (thesis §4.5.5): pocketsphinx and espeak-ng, a feature option
# (-Dspeech=auto|enabled|disabled); tools/setup.sh installs both, so it is on by default.
pocketsphinx = dependency('pocketsphinx', required : get_option('speech'), include_type : 'system')
sphinxbase = dependency('sphinxbase', required : get_option('speech'), include_type : 'system')
espeak = dependency('espeak-ng', required : get_option('speech'), include_type : 'system')
speech_enabled = pocketsphinx.found() and sphinxbase.found() and espeak.found()
if speech_enabled
  speech_lib = static_library('osm_speech',
    'audio.cpp',
    'closed_loop.cpp',
    'recognizer.cpp',
    'recognizer_grammar.cpp',
    'synthesizer.cpp',
    include_directories : inc,
    dependencies : [engine_language_dep, pocketsphinx, sphinxbase, espeak],
    install : true)
  speech_dep = declare_dependency(link_with : speech_lib, include_directories : inc,
    dependencies : [engine_language_dep, pocketsphinx, sphinxbase, espeak],
    compile_args : '-DOSM_SPEECH=1')
  install_headers('audio.hpp', 'closed_loop.hpp', 'recognizer.hpp', 'recognizer_grammar.hpp', 'synthesizer.hpp',
    subdir : 'osm/hal/speech')
else
  speech_dep = declare_dependency()
endif
