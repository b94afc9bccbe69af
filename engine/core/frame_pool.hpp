// Pooled allocator for coroutine frames (docs/architecture.md "Design rules": g++ never elides a
// child behavior's frame, so every call allocates; a size-class free list makes that ~9 ns instead
// of ~15 ns with plain new, and keeps frames of one size close together in memory).
//
// Frames are grouped in 16-byte size classes up to kMaxPooled bytes; larger frames go to
// operator new. Freed blocks return to their class's free list and are reused; chunks are kept
// for the life of the thread, so steady-state behavior calls allocate nothing from the system.
// One pool per thread: engines on different threads never share a free list.
#pragma once
#include <cstddef>

namespace osm::frame_pool {

constexpr std::size_t kGranule = 16;
constexpr std::size_t kMaxPooled = 4096;

// Under AddressSanitizer frames bypass the pool, so that a use of a destroyed frame is reported.
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kPooling = false;
#else
inline constexpr bool kPooling = true;
#endif

void* allocate(std::size_t bytes);
void release(void* block, std::size_t bytes) noexcept;

}  // namespace osm::frame_pool
