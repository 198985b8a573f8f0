#pragma once

#include <filesystem>
#include <functional>
#include <string>

namespace hycar {

// How much memory reading one input file may take, and the INI key that sets it, which the
// refusal names so that the user knows what to raise.
struct MemoryCap {
  double mib = 1024;
  std::string setting;  // e.g. "[world] model_max_memory_mib"
  // And the CPU time it may take (RLIMIT_CPU): a reader caught in a loop, as assimp's PLY
  // importer is on a 330-byte file fuzz_model found, is killed past it instead of hanging.
  double cpu_seconds = 300;
};

// Reads `file` with `read` in a forked child process whose address space may grow by at most
// `cap` beyond what the process already maps (RLIMIT_AS), and returns the bytes `read` returned
// (its result, serialised by the caller). This bounds what any reader can take, for inputs
// nobody has seen yet as much as for known ones: a file that makes the reader allocate past the
// cap fails that allocation at once, instead of growing until the machine swaps or the OOM
// killer takes the whole batch, and a reader that crashes takes only the child with it.
//
// Throws InputError naming the file when the read needs more than the cap ("... the cap set by
// cap.setting"), when the child dies (a crash in the reader, or past cap.cpu_seconds), or with the
// location and problem of an InputError `read` threw; any other exception of `read` comes back as
// std::runtime_error with its message.
//
// The cost is a fork (the page tables are copied, a few milliseconds for a process of a few
// hundred MiB) plus the result's trip through a pipe. Only the calling thread exists in the
// child, so `read` must not wait on locks other threads of the caller may hold; glibc's malloc
// and the libraries' own readers take none across calls.
std::string read_within_memory_cap(const std::filesystem::path& file, const MemoryCap& cap,
                                   const std::function<std::string()>& read);

}  // namespace hycar
