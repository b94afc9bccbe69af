// An input file read whole, never without bound (docs/reliability.md "A hostile environment"):
// opened without blocking and accepted only as a regular file — a folder, a device (/dev/zero),
// a FIFO or a socket is refused naming its kind, so that nothing waits for a writer or reads
// for ever — and read with the size limit enforced while reading, so that a file larger than
// the limit (or one that grows while it is read) is refused before it fills memory.
#pragma once
#include <cstddef>
#include <string>

#include "engine/base/errors.hpp"

namespace osm {

// "PATH: what is wrong" — the path as given, the reason in the system's or the limit's words.
class InputError : public RuntimeError {
 public:
  using RuntimeError::RuntimeError;
};

// The whole of `path`, at most `max_bytes` of it; InputError otherwise. `what` names the file's
// role in the message ("the scenario", "the trace").
std::string read_input(const std::string& path, std::size_t max_bytes, const char* what);

// "a folder", "a device", "a FIFO", "a socket", "a regular file", … for the file mode `mode`.
const char* file_kind(unsigned mode);

}  // namespace osm
