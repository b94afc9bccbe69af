sqlite = dependency('sqlite3', include_type : 'system')

engine_lib = static_library('osm_engine',
  'behavior_class.cpp',
  'belief_context.cpp',
  'engine.cpp',
  'frame_pool.cpp',
  'grammar.cpp',
  'history.cpp',
  'lexicon.cpp',
  'motivation.cpp',
  'outcome_store.cpp',
  'parser.cpp',
  'plan_execution.cpp',
  'planner.cpp',
  'planning.cpp',
  'prediction.cpp',
  'reference.cpp',
  'process_ref.cpp',
  'resources.cpp',
  'trace.cpp',
  'trace_reader.cpp',
  include_directories : inc,
  dependencies : sqlite)

engine_dep = declare_dependency(link_with : engine_lib, include_directories : inc,
  dependencies : sqlite)
