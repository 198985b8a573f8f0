#pragma once

// What the fuzz targets share: the input as a file, since every reader takes a path, and the
// refusals that are a reader's correct answer to bad bytes rather than findings.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <new>
#include <string>

#include "hycar/core/input_error.h"

namespace hycar::fuzz {

// A directory of this process's own under the temp dir (tools/fuzz.sh points TMPDIR at
// /dev/shm, so that writing each input costs no disk), removed when the process ends.
inline const std::filesystem::path& scratch_dir() {
  struct Dir {
    std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("hycar-fuzz-" + std::to_string(::getpid()));
    Dir() { std::filesystem::create_directories(path); }
    ~Dir() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static const Dir dir;
  return dir.path;
}

// Writes `size` bytes to scratch_dir()/name, whose extension is what the reader chooses by.
inline std::filesystem::path input_file(const std::string& name, const std::uint8_t* data,
                                        std::size_t size) {
  const std::filesystem::path file = scratch_dir() / name;
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return file;
}

// Runs `read` on an input. An InputError is the reader refusing it; every other exception
// escapes, and libFuzzer reports it: the readers promise InputError for bad input. Except
// std::bad_alloc, a finding too, which aborts here, once the heap is free again: escaping with
// the heap still at the limit, it left libFuzzer no memory to write the input out (the first
// DXF one was lost so).
template <class Read>
void expect_result_or_refusal(Read&& read) {
  bool out_of_memory = false;
  try {
    read();
  } catch (const InputError&) {
  } catch (const std::bad_alloc&) {
    out_of_memory = true;
  }
  if (out_of_memory) {
    std::fputs("fuzz: the reader needed more than the heap limit\n", stderr);
    std::abort();
  }
}

// The same for the readers that run under the memory cap (models, rawlogs, MRPT grids), where a
// std::bad_alloc is the cap refusing the input too: the targets call them without the fork of
// read_within_memory_cap (a fork per input would cost most of the fuzzer's time), and the
// allocation that fails here (throwing_new.cpp) fails there under RLIMIT_AS, which
// read_within_memory_cap reports as over the cap. The DXF and INI readers have no cap, so there
// a std::bad_alloc is a finding: a file that takes that much memory.
template <class Read>
void expect_result_or_capped_refusal(Read&& read) {
  try {
    read();
  } catch (const InputError&) {
  } catch (const std::bad_alloc&) {
  }
}

}  // namespace hycar::fuzz
