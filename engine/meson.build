# The engine in its subsystems (docs/architecture.md "The engine's subsystems"), each a static
# library with what it depends on declared; the folders are the thesis's perspectives:
#   base      integer time, values, ids, UTF-8, bounded input files and whole output files — the
#             words every other part is written in
#   trace     the event trace and its reader (determinism's oracle)
#   belief    the belief context: schemas, interaction histories, reference matching (§3.3, §3.5.1)
#   core      behavior processes, the scheduler, resources, the Engine (§3.2)
#   planning  motivations, plan hierarchies, the planner, prediction and its store (§3.4)
#   language  grammar, lexicon and parser (§3.5)
# language and trace need only base; belief needs base; core needs belief and trace; planning core.
sqlite = dependency('sqlite3', include_type : 'system')
simdjson = dependency('simdjson', include_type : 'system')  # the trace reader

subsystems = [
  # name, sources, headers, the subsystems and libraries it depends on
  ['base', ['input_file.cpp', 'output_file.cpp', 'partial_files.cpp', 'utf8.cpp'],
    ['errors.hpp', 'ids.hpp', 'input_file.hpp', 'output_file.hpp', 'partial_files.hpp',
    'time.hpp', 'utf8.hpp', 'value.hpp'], [], []],
  ['trace', ['trace.cpp', 'trace_reader.cpp'], ['events.hpp', 'trace.hpp', 'trace_reader.hpp'], ['base'],
    [simdjson]],
  ['belief', ['belief_context.cpp', 'history.cpp', 'reference.cpp'],
    ['belief_context.hpp', 'field.hpp', 'history.hpp', 'reference.hpp', 'schema.hpp'], ['base'], []],
  ['core', ['behavior_class.cpp', 'engine.cpp', 'failure.cpp', 'frame_pool.cpp', 'process_ref.cpp',
    'resources.cpp'],
    ['awaitables.hpp', 'behavior.hpp', 'behavior_class.hpp', 'body.hpp', 'engine.hpp', 'failure.hpp',
    'frame_pool.hpp', 'outcome.hpp', 'parameters.hpp', 'process.hpp', 'process_ref.hpp',
    'resources.hpp'], ['belief', 'trace'], []],
  ['planning', ['motivation.cpp', 'outcome_store.cpp', 'plan_execution.cpp', 'planner.cpp',
    'planning.cpp', 'prediction.cpp'],
    ['motivation.hpp', 'outcome_store.hpp', 'plan_fragment.hpp', 'planning.hpp',
    'prediction.hpp'], ['core'], [sqlite]],
  ['language', ['grammar.cpp', 'lexicon.cpp', 'parser.cpp'],
    ['grammar.hpp', 'lexicon.hpp', 'parser.hpp'], ['base'], []],
]
engine_subsystem_deps = {}
foreach s : subsystems
  name = s[0]
  deps = s[4]
  foreach used : s[3]
    deps += engine_subsystem_deps[used]
  endforeach
  sources = []
  foreach f : s[1]
    sources += name / f
  endforeach
  headers = []
  foreach f : s[2]
    headers += name / f
  endforeach
  lib = static_library('osm_engine_' + name, sources,
    include_directories : inc, dependencies : deps, install : true)
  engine_subsystem_deps += {name : declare_dependency(link_with : lib,
    include_directories : inc, dependencies : deps)}
  # The embedding API (docs/embedding.md): headers under include/osm/engine/NAME.
  install_headers(headers, subdir : 'osm/engine' / name)
endforeach

# The whole engine, for the parts that use all of it.
engine_dep = declare_dependency(dependencies : [engine_subsystem_deps['planning'],
  engine_subsystem_deps['language']])
engine_language_dep = engine_subsystem_deps['language']
