// Regression tests on what fuzz_model found in model import (tests/fuzz/, tools/fuzz.sh): the
// inputs as it wrote them, less its first byte (the extension), read with the real, capped
// import.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>
#include <utility>

#include "hycar/core/input_error.h"
#include "simrob3d/model_import.h"
#include "support/paths.h"

namespace {

using hycar::test::kFuzzDataDir;

std::string slice_refusal(const std::filesystem::path& model,
                          const simrob3d::ModelImportOptions& options = {}) {
  try {
    (void)simrob3d::slice_model(model, options);
  } catch (const hycar::InputError& e) {
    return e.what();
  }
  return "not refused";
}

}  // namespace

TEST_CASE("an ASE model on which assimp reads wild memory is refused, not a crash",
          "[simulator][model][fuzz]") {
  // assimp 5.2.5's ASE importer follows an index the file gives it; only the import's child
  // process dies, and the model is refused by name.
  const auto model = kFuzzDataDir / "wild-read.ase";
  CHECK(slice_refusal(model) ==
        model.string() +
            ": cannot be read: its reader was killed by signal 11 (Segmentation fault)");
}

TEST_CASE("a PLY model on which assimp loops is refused past the import's CPU time limit",
          "[simulator][model][fuzz]") {
  // assimp 5.2.5's PLY reader seeks in a loop on it (fuzz_model: over 10 s); the import's child
  // process is killed at the limit, here 3 s.
  const auto model = kFuzzDataDir / "endless.ply";
  simrob3d::ModelImportOptions options;
  options.memory.cpu_seconds = 3;
  CHECK(slice_refusal(model, options) ==
        model.string() +
            ": cannot be read: its reader was killed by signal 24 (CPU time limit "
            "exceeded)");
}

TEST_CASE("a compressed X model whose zlib stream assimp leaves open is refused in one line",
          "[simulator][model][fuzz]") {
  // assimp 5.2.5's X importer inflates MSZIP blocks and, on a corrupt one, returns without ending
  // the zlib stream (fuzz_model: LeakSanitizer, 7160 bytes from inflateInit2_). The leak dies
  // with the import's child process; the model is refused by name.
  const auto model = kFuzzDataDir / "mszip-leak.x";
  CHECK(slice_refusal(model) ==
        model.string() + ": cannot read model: X: Failed to decompress MSZIP-compressed data");
}

TEST_CASE("a COLLADA model on which assimp aborts is refused, not a crash",
          "[simulator][model][fuzz]") {
  // assimp 5.2.5 calls abort() on it, inside its COLLADA importer (fuzz_model, this session);
  // only the import's child process dies, and the model is refused by name.
  const auto model = kFuzzDataDir / "abort.dae";
  CHECK(slice_refusal(model) ==
        model.string() + ": cannot be read: its reader was killed by signal 6 (Aborted)");
}

TEST_CASE("models with a vertex 1e26 m out or NaN are sliced without an undefined conversion",
          "[simulator][model][fuzz]") {
  // The slicer's welding grid cast the cell index of such a coordinate to a 64-bit integer:
  // undefined (UBSan's findings in fuzz_model; CI's UBSan run of this case reports them). Cell
  // indices are clamped now, a NaN's is cell 0, and the models are refused like any other.
  for (const auto& [name, chains] :
       {std::pair{"far-vertex.3ds", 4}, std::pair{"nan-vertex.3ds", 2}}) {
    const auto model = kFuzzDataDir / name;
    CHECK(slice_refusal(model) ==
          model.string() + ": no outline closes at 0.10 m above the floor (" +
              std::to_string(chains) + " open chains): is the model a closed surface?");
  }
}
