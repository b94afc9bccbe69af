// The speaker behind `osm run --speak DIR` (tools/cli/speech.cpp).
#pragma once
#include <functional>
#include <string>

namespace osm::cli {

// Writes each utterance it is given to DIR/said-NNN-TTTT.TTs.wav (espeak-ng, 16 kHz); nothing
// when this build has no speech.
std::function<void(const std::string& text, double now_s)> speaker(const std::string& dir);

}  // namespace osm::cli
