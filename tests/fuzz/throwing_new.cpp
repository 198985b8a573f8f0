// The global allocation functions of every fuzz target, on malloc, throwing std::bad_alloc where
// the readers, run under the memory cap, would see it (fuzz_input.h counts it as the cap's
// refusal): ASan's own operator new reports an allocation it refuses as an out-of-memory crash
// even with allocator_may_return_null. A request is refused when ASan refuses it (over
// max_allocation_size_mb, see tools/fuzz.sh), and when it would take the heap past 256 MiB:
// the cap RLIMIT_AS enforces is on the sum, not on one request, so a file that asks for a
// billion small objects is refused here as it is there. 256 MiB, a quarter of the readers'
// default cap, because every input that hits it first fills it, and under ASan 1 GiB took the
// rawlog target down to 5 exec/s and near libFuzzer's 2 GiB RSS limit. The cost: ASan no longer
// tells new/delete from malloc/free, so a mismatch between them goes unreported.
#include <sanitizer/allocator_interface.h>

#include <cstdlib>
#include <new>

namespace {

constexpr std::size_t kCapBytes = std::size_t{256} * 1024 * 1024;

bool over_cap(std::size_t size) {
  return size > kCapBytes || __sanitizer_get_current_allocated_bytes() > kCapBytes - size;
}

void* allocate(std::size_t size) {
  if (over_cap(size))
    throw std::bad_alloc();
  if (void* p = std::malloc(size == 0 ? 1 : size))
    return p;
  throw std::bad_alloc();
}

void* allocate(std::size_t size, std::align_val_t align) {
  if (over_cap(size))
    throw std::bad_alloc();
  void* p = nullptr;
  const auto a = static_cast<std::size_t>(align);
  if (::posix_memalign(&p, a < sizeof(void*) ? sizeof(void*) : a, size == 0 ? 1 : size) == 0)
    return p;
  throw std::bad_alloc();
}

}  // namespace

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
  return over_cap(size) ? nullptr : std::malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  return over_cap(size) ? nullptr : std::malloc(size == 0 ? 1 : size);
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
