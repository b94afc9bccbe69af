behaviors_lib = static_library('osm_behaviors',
  'actions.cpp',
  'body_schemas.cpp',
  'language.cpp',
  'places.cpp',
  'questions.cpp',
  'contact.cpp',
  'data_dir.cpp',
  'hand_clearance.cpp',
  'looking.cpp',
  'object_schemas.cpp',
  'plans.cpp',
  'touch_tracking.cpp',
  'trisk.cpp',
  'understanding.cpp',
  'visual_tracking.cpp',
  'vision/color_model.cpp',
  'vision/mean_shift.cpp',
  'vision/segmenter.cpp',
  'vision/shape_context.cpp',
  'vision/top_face.cpp',
  'vision/vision.cpp',
  include_directories : inc,
  dependencies : [hal_dep, opencv],
  cpp_args : ['-DOSM_INSTALLED_DATA_DIR="' + (get_option('prefix') / get_option('datadir') / 'osm') + '"'],
  install : true)

behaviors_dep = declare_dependency(link_with : behaviors_lib, include_directories : inc,
  dependencies : [hal_dep, opencv])

# The embedding API (docs/embedding.md): headers under include/osm/behaviors.
install_headers(
  'action_config.hpp',
  'belief_read.hpp',
  'category_vote.hpp',
  'data_dir.hpp',
  'perception_config.hpp',
  'pose_value.hpp',
  'trisk.hpp',
  'understanding.hpp',
  subdir : 'osm/behaviors')
install_headers(
  'vision/color_model.hpp',
  'vision/mean_shift.hpp',
  'vision/segmenter.hpp',
  'vision/shape_context.hpp',
  'vision/table_point.hpp',
  'vision/top_face.hpp',
  'vision/vision.hpp',
  subdir : 'osm/behaviors/vision')
# The behaviors' models, read by start_trisk from share/osm/behaviors.
install_data('vision/colors.train', 'vision/shapes.train',
  install_dir : get_option('datadir') / 'osm/behaviors/vision')
install_data('language/grammar.cfg', 'language/lexicon.txt', 'language/pronunciations.dict',
  install_dir : get_option('datadir') / 'osm/behaviors/language')
