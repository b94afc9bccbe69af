// thesis §4.5 and §3.5: the Trisk instance's models — what its behavior processes only read:
// the colour categories (§4.5.2), the shape examples (§4.5.4), the grammar and lexicon of the
// language perspective (§3.5) with the lexical database that relates other words to the
// lexicon's (related_words.hpp; none in a build without WordNet) and the reading of misspelt words
// as the lexicon's (spelling.hpp), and the perception and action settings. Built once (loading
// trains the colour table and reads the files) and shared read-only by any number of Trisk
// instances: the runs of a chain or a batch, the items of a test. The live state the processes
// share is the Trisk object's (trisk.hpp), never these.
#pragma once
#include <memory>
#include <string>

#include "behaviors/action_config.hpp"
#include "behaviors/perception_config.hpp"
#include "behaviors/related_words.hpp"
#include "behaviors/spelling.hpp"
#include "behaviors/vision/color_model.hpp"
#include "behaviors/vision/shape_context.hpp"
#include "engine/language/parser.hpp"

namespace osm::behaviors {

struct TriskModels {
  vision::ColorModel colors;
  vision::ShapeModel shapes;
  Parser parser;
  PerceptionConfig config;
  ActionConfig actions;
  std::shared_ptr<const RelatedWords> related;
  Spelling spelling;

  // From the files below `data` (behaviors/ in the source tree): vision/colors.train,
  // vision/shapes.train, language/grammar.cfg and language/lexicon.txt; each file's own error
  // (naming it and the line) if one cannot be read.
  static std::shared_ptr<const TriskModels> load(const std::string& data,
                                                 PerceptionConfig config = {},
                                                 ActionConfig actions = {});
};

}  // namespace osm::behaviors
