// Model import through assimp and the slicer, as the simulator reads a [world] model.
#include <array>
#include <string_view>

#include "fuzz_input.h"
#include "simrob3d/model_import.h"

namespace {

// assimp picks its importer by extension, so the input's first byte picks one (tools/fuzz.sh
// prefixes each seed model with the byte of its extension) and the rest is the file.
constexpr std::array<std::string_view, 12> kExtensions{
    ".obj", ".stl", ".dae", ".off", ".ply", ".3ds", ".ase", ".ac", ".nff", ".x", ".lwo", ".irr"};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0)
    return 0;
  const std::string name = "model" + std::string(kExtensions[data[0] % kExtensions.size()]);
  const auto model = hycar::fuzz::input_file(name, data + 1, size - 1);
  hycar::fuzz::expect_result_or_capped_refusal(
      [&] { (void)simrob3d::slice_model_unbounded(model, simrob3d::ModelImportOptions{}); });
  return 0;
}
