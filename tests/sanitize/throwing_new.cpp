// The global allocation functions of an AddressSanitizer build, on malloc, throwing
// std::bad_alloc where the C++ standard says they do. ASan's own operator new reports a request
// it cannot meet as an out-of-memory crash even with allocator_may_return_null; and in a child
// whose address space the memory cap bounds (read_within_memory_cap), that report itself needs
// memory and hangs in the symbolizer. Here a failed malloc (null, with allocator_may_return_null=1)
// becomes std::bad_alloc, which the readers under the cap turn into the cap's refusal, as in a
// build without ASan.
//
// hycar_sanitizer_cap_heap also sets a limit on the live heap, past which a request is refused
// the same way. The memory cap's child (read_within_memory_cap) sets it to its heap plus the cap:
// ASan's allocator reserves its address space when the process starts and serves small blocks
// from that reservation, so RLIMIT_AS bounds only its large mappings, and a file asking for 77
// million small objects was read on past the cap until it failed as corrupt. The fuzz targets,
// which read without the cap's child, set it too (../fuzz/fuzz_heap_cap.cpp).
//
// The cost: ASan no longer tells new/delete from malloc/free, so a mismatch between them goes
// unreported; heap overflows, use after free and leaks are still found.
#include <sanitizer/allocator_interface.h>

#include <atomic>
#include <cstdlib>
#include <new>

namespace {

// The live heap the process may reach (0: no limit), set once before the reading it bounds.
std::atomic<std::size_t> heap_limit{0};

bool over_cap(std::size_t size) {
  const std::size_t limit = heap_limit.load(std::memory_order_relaxed);
  return limit > 0 && (size > limit || __sanitizer_get_current_allocated_bytes() > limit - size);
}

// The standard's loop: while the request cannot be met, call the new-handler if there is one
// (read_within_memory_cap's notes that the cap was hit, then throws), else throw.
template <typename Try>
void* allocate_with(const Try& attempt) {
  while (true) {
    if (void* p = attempt())
      return p;
    const std::new_handler handler = std::get_new_handler();
    if (!handler)
      throw std::bad_alloc();
    handler();
  }
}

void* allocate(std::size_t size) {
  return allocate_with(
      [size]() -> void* { return over_cap(size) ? nullptr : std::malloc(size == 0 ? 1 : size); });
}

void* allocate(std::size_t size, std::align_val_t align) {
  const auto a = static_cast<std::size_t>(align);
  return allocate_with([size, a]() -> void* {
    void* p = nullptr;
    if (over_cap(size) ||
        ::posix_memalign(&p, a < sizeof(void*) ? sizeof(void*) : a, size == 0 ? 1 : size) != 0)
      return nullptr;
    return p;
  });
}

}  // namespace

extern "C" void hycar_sanitizer_cap_heap(std::size_t growth_bytes) {
  heap_limit.store(__sanitizer_get_current_allocated_bytes() + growth_bytes,
                   std::memory_order_relaxed);
}

void* operator new(std::size_t size) {
  return allocate(size);
}
void* operator new[](std::size_t size) {
  return allocate(size);
}
void* operator new(std::size_t size, std::align_val_t align) {
  return allocate(size, align);
}
void* operator new[](std::size_t size, std::align_val_t align) {
  return allocate(size, align);
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return allocate(size);
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return allocate(size);
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}
void* operator new(std::size_t size, std::align_val_t align, const std::nothrow_t&) noexcept {
  try {
    return allocate(size, align);
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, std::align_val_t align, const std::nothrow_t&) noexcept {
  try {
    return allocate(size, align);
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}

void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  std::free(p);
}
