behaviors_lib = static_library('osm_behaviors',
  'vision/color_model.cpp',
  'vision/segmenter.cpp',
  include_directories : inc,
  dependencies : [hal_dep])

behaviors_dep = declare_dependency(link_with : behaviors_lib, include_directories : inc,
  dependencies : [hal_dep])
