behaviors_lib = static_library('osm_behaviors',
  'body_schemas.cpp',
  'looking.cpp',
  'object_schemas.cpp',
  'trisk.cpp',
  'visual_tracking.cpp',
  'vision/color_model.cpp',
  'vision/mean_shift.cpp',
  'vision/segmenter.cpp',
  'vision/shape_context.cpp',
  'vision/vision.cpp',
  include_directories : inc,
  dependencies : [hal_dep, opencv])

behaviors_dep = declare_dependency(link_with : behaviors_lib, include_directories : inc,
  dependencies : [hal_dep, opencv])
