#pragma once

#include <exception>
#include <filesystem>
#include <functional>
#include <iostream>
#include <string>
#include <string_view>

#include "hycar/core/atomic_file.h"
#include "hycar/core/input_error.h"

// The command line of the generators of maps/ and tests/data/plans/: `NAME OUTDIR`, which
// `make` fills. -h and --help print the usage; any other option is refused rather than taken
// for a directory name ("--help" once became a directory of plans).
inline int run_generator(const std::string& name, int argc, char** argv,
                         const std::function<void(const std::filesystem::path&)>& make) {
  const std::string_view arg = argc == 2 ? argv[1] : "";
  const std::string usage = "usage: " + name + " OUTDIR\n";
  if (arg == "-h" || arg == "--help") {
    std::cout << usage;
    return 0;
  }
  if (argc != 2 || arg.starts_with('-')) {
    std::cerr << usage;
    return 2;
  }
  try {
    const std::filesystem::path out = argv[1];
    hycar::ensure_writable_directory(out);
    make(out);
  } catch (const hycar::InputError& e) {
    std::cerr << name << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << name << ": internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
