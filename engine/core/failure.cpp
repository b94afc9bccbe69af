// thesis §3.4.3 — see failure.hpp.
#include "engine/core/failure.hpp"

namespace osm {

std::string words(const Failure& f) {
  using K = Failure::Kind;
  switch (f.kind) {
    case K::Said:
    case K::Reply:
    case K::Cancelled: return f.text;
    case K::LostResource: return "lost resource " + f.text;
    case K::Exception: return "exception: " + f.text;
    case K::ChildFailed: return f.text + " failed: " + (f.cause ? words(*f.cause) : "");
    case K::ChildVanished: return "child " + std::to_string(f.number) + " vanished";
    case K::NoPlan:
      return "no plan for " + f.text + (f.cause ? "; the last try: " + words(*f.cause) : "");
    case K::Step:
      return "step " + std::to_string(f.number) + ": " + (f.cause ? words(*f.cause) : "");
  }
  return f.text;
}

const Failure& innermost(const Failure& f) {
  const Failure* at = &f;
  while (at->cause) at = at->cause.get();
  return *at;
}

}  // namespace osm
