// thesis §3.5.2, §5.2.1–5.2.2: understanding a parse tree of Trisk's grammar
// (behaviors/language/grammar.cfg) — what it asks the robot to do, before anything is done: the
// requests to make one after another, a correction of the running one, or a reply. The Language
// process (language.cpp) acts on it.
#pragma once
#include <string>
#include <vector>

#include "engine/ids.hpp"
#include "engine/parser.hpp"

namespace osm::behaviors {

// One request to the social motivation: a fragment and the noun phrases it is bound to.
struct Request {
  std::string fragment;
  std::vector<std::string> phrases;
  bool description = false;  // a SetX: requested at once, never queued
  // A place ("to the left of the green block"): its relation or direction, and the landmark's
  // noun phrase (empty for a bare direction: the object itself is the landmark).
  std::string place{}, landmark{};
  std::string other{};  // "between the x and the y": the y (x is the landmark)
  // A plural noun phrase ("the circles"): the request is made once for every object it fits
  // but those `except` fits ("the green one"), each bound to its object (language.cpp).
  bool plural = false;
  std::string except{};
  SchemaId object = kNoSchema;  // the object the first phrase names, once known
  std::string manner{};         // "slow" or "quick": how fast the arm moves for it
};

// What an understood utterance asks for: requests to make one after another (§5.2.1: "touch
// the x and the y" is a sequential plan), or a correction of the last one, or a reply.
struct Understood {
  std::vector<Request> sequence;
  std::string correction;  // "no, the red square": the noun phrase that replaces the last one
  const ParseNode* corrected_place = nullptr;  // "no, to the right": the place that replaces it
                                               // (a node of the parse tree it came from)
  std::string reply;                           // when nothing can be done
  bool stop = false;  // "stop", "wait", "never mind": withdraw what is running, halt the arm
  // "if there is a black circle, …": the noun phrase that must fit an object for the sequence to
  // be done (else the robot says there is none, and does nothing).
  std::string condition;
  // "pick up the blue circle or the red square": the noun phrases of which the request's is to
  // be one (the Language process chooses, and says which).
  std::vector<std::string> choices;
  // What to say instead of "okay" ("together with …": which one first).
  std::string note;
};

// Sets `r`'s place from a Place node ("to the left of the green block", "to the right").
void read_place(const ParseNode& place, Request& r);

// What `utterance` (a parse tree's root, an Utterance) asks for. A question is not understood
// here (questions.cpp answers it).
Understood understand(const ParseNode& utterance);

}  // namespace osm::behaviors
