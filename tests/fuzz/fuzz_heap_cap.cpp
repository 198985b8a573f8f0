// The live-heap limit of every fuzz target, set before the first input. The targets call the
// capped readers without the fork of read_within_memory_cap (see fuzz_input.h), so the allocation
// functions of the ASan build (../sanitize/throwing_new.cpp) refuse what would take the live heap
// past 256 MiB, as RLIMIT_AS would in the capped child: a quarter of the readers' default cap,
// because every input that hits it first fills it, and under ASan 1 GiB took the rawlog target
// down to 5 exec/s and near libFuzzer's 2 GiB RSS limit.
#include <cstddef>

extern "C" void hycar_sanitizer_cap_heap(std::size_t growth_bytes);

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  hycar_sanitizer_cap_heap(std::size_t{256} * 1024 * 1024);
  return 0;
}
