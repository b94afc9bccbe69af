// Pooled allocator for coroutine frames — see frame_pool.hpp.
#include "engine/core/frame_pool.hpp"

#include <array>
#include <memory>
#include <new>
#include <vector>

namespace osm::frame_pool {
namespace {

constexpr std::size_t kClasses = kMaxPooled / kGranule;
constexpr std::size_t kChunkBytes = 64 * 1024;

struct FreeBlock {
  FreeBlock* next;
};

class Pool {
 public:
  void* allocate(std::size_t cls) {
    FreeBlock*& head = free_[cls];
    if (head == nullptr) refill(cls);
    FreeBlock* block = head;
    head = block->next;
    return block;
  }

  void release(void* p, std::size_t cls) noexcept {
    auto* block = static_cast<FreeBlock*>(p);
    block->next = free_[cls];
    free_[cls] = block;
  }

 private:
  // Carve a fresh chunk into blocks of one class and push them so that the lowest address is
  // handed out first (frames allocated in sequence lie in sequence in memory).
  void refill(std::size_t cls) {
    const std::size_t block_bytes = (cls + 1) * kGranule;
    const std::size_t count = kChunkBytes / block_bytes;
    chunks_.push_back(std::make_unique<std::byte[]>(count * block_bytes));
    std::byte* base = chunks_.back().get();
    for (std::size_t i = count; i-- > 0;) release(base + i * block_bytes, cls);
  }

  std::array<FreeBlock*, kClasses> free_{};
  std::vector<std::unique_ptr<std::byte[]>> chunks_;
};

Pool& pool() {
  thread_local Pool instance;
  return instance;
}

std::size_t size_class(std::size_t bytes) { return (bytes - 1) / kGranule; }

}  // namespace

void* allocate(std::size_t bytes) {
  if (!kPooling || bytes > kMaxPooled || bytes == 0) return ::operator new(bytes);
  return pool().allocate(size_class(bytes));
}

void release(void* block, std::size_t bytes) noexcept {
  if (!kPooling || bytes > kMaxPooled || bytes == 0) {
    ::operator delete(block);
    return;
  }
  pool().release(block, size_class(bytes));
}

}  // namespace osm::frame_pool
