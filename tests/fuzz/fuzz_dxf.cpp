// The DXF reader and the whole polygon pipeline, as hycar-dxf2topo runs them at its default
// settings (layer roles and wall style inferred, grid, topology, its exports).
#include "fuzz_input.h"
#include "hycar/maps/environment.h"
#include "hycar/maps/map_outputs.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const hycar::maps::MapsConfig config = [] {
    auto c = hycar::maps::MapsConfig::load(hycar::config::ConfigFile());
    // The default cap lets a drawing ask for a 2 GiB grid, which is allowed but would take the
    // fuzzer past its RSS limit; the check that enforces the cap is the same at 256 MiB.
    c.grid.max_memory_mib = 256;
    return c;
  }();
  const auto dxf = hycar::fuzz::input_file("input.dxf", data, size);
  hycar::fuzz::expect_result_or_refusal([&] {
    const auto env = hycar::maps::Environment::build(dxf, config, true);
    hycar::maps::write_map_outputs(env, hycar::fuzz::scratch_dir() / "out",
                                   {.grid = false, .topology = true});
  });
  return 0;
}
