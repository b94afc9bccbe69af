// The speaker behind `osm run --speak DIR` (tools/cli/speech.cpp).
#pragma once
#include <memory>
#include <string>

#include "sim/run_observer.hpp"

namespace osm::cli {

// Writes each utterance of the run to DIR/said-NNN-TTTT.TTs.wav (espeak-ng, 16 kHz); none
// when this build has no speech.
std::unique_ptr<sim::RunObserver> speaker(const std::string& dir);

}  // namespace osm::cli
