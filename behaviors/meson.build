# The parts of the Trisk instance, in the order they are defined (behaviors/README.md): NAME.cpp
# defines `void define_NAME(Trisk&, TriskStart&)`. A new part is its file and a line here.
trisk_parts = [
  'body_schemas',     # §4.7.1, §4.7.3 the body schemas and their coordination
  'visual_tracking',  # §4.7.2 segmentation and the visual trackers
  'object_schemas',   # §4.8 object schemas, their coordination and categories
  'looking',          # §4.7.3 where the camera looks; hearing and speaking
  'contact',          # §4.7.1 contact, collision and grasp detection
  'touch_tracking',   # §4.7.1 touch trackers
  'actions',          # §4.7.1 object-directed actions
  'plans',            # §4.9 conditions, plan fragments, motivations (with a planner)
  'language',         # §3.5 the parser, reference processes, verbs (with a planner)
  'places',           # §4.9 the places the person names (with a planner)
  'manipulation',     # §4.7.1, §4.9 pushing and turning an object (with a planner)
]
trisk_parts_conf = configuration_data()
trisk_parts_lines = []
foreach part : trisk_parts
  trisk_parts_lines += 'OSM_TRISK_PART(' + part + ')'
endforeach
trisk_parts_conf.set('PARTS', '\n'.join(trisk_parts_lines))
trisk_parts_hpp = configure_file(input : 'trisk_parts.hpp.in', output : 'trisk_parts.hpp',
  configuration : trisk_parts_conf)
behaviors_sources = []
foreach part : trisk_parts
  behaviors_sources += part + '.cpp'
endforeach
# WordNet (Debian's wordnet-dev and wordnet-base) relates a word the lexicon lacks to words it
# has; without it an unknown word is only named (related_words.hpp).
wordnet = cxx.find_library('wordnet', required : get_option('wordnet'),
  has_headers : ['wn.h'])
wordnet_enabled = wordnet.found()
behaviors_lib = static_library('osm_behaviors',
  behaviors_sources,
  'discourse.cpp',
  'hand_clearance.cpp',
  'meaning.cpp',
  'motion.cpp',
  'politeness.cpp',
  'questions.cpp',
  'referents.cpp',
  'related_words.cpp',
  'spelling.cpp',
  'trisk.cpp',
  'understanding.cpp',
  'vision/color_model.cpp',
  'vision/mean_shift.cpp',
  'vision/segmenter.cpp',
  'vision/shape_context.cpp',
  'vision/top_face.cpp',
  'vision/vision.cpp',
  include_directories : inc,
  dependencies : [hal_dep, opencv, wordnet],
  cpp_args : wordnet_enabled ? ['-DOSM_WORDNET'] : [],
  install : true)

# Where the installed data is (data_dir.hpp), found beside this library: a shared library of
# its own, so that a controller built against an install finds the data after the install was
# moved, with no variable set (docs/embedding.md). osm itself does not use it (tools/cli/data.hpp).
data_lib = shared_library('osm_data', 'data_dir.cpp',
  include_directories : inc,
  cpp_args : '-DOSM_INSTALLED_DATA_DIR="' + (get_option('prefix') / get_option('datadir') / 'osm') + '"',
  dependencies : cxx.find_library('dl'),
  install : true)
data_dep = declare_dependency(link_with : data_lib, include_directories : inc)

behaviors_dep = declare_dependency(link_with : behaviors_lib, include_directories : inc,
  dependencies : [hal_dep, opencv, wordnet])

# The embedding API (docs/embedding.md): headers under include/osm/behaviors.
install_headers(
  'action_config.hpp',
  'belief_read.hpp',
  'category_vote.hpp',
  'class_names.hpp',
  'data_dir.hpp',
  'discourse.hpp',
  'history_fields.hpp',
  'meaning.hpp',
  'models.hpp',
  'motion.hpp',
  'perception_config.hpp',
  'pose_value.hpp',
  'questions.hpp',
  'referents.hpp',
  'related_words.hpp',
  'spelling.hpp',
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
install_data('language/grammar.cfg', 'language/lexicon.txt', 'language/spoken.cfg',
  'language/pronunciations.dict',
  install_dir : get_option('datadir') / 'osm/behaviors/language')
