// The DXF reader and the whole polygon pipeline, as hycar-dxf2topo runs them at its default
// settings (layer roles and wall style inferred, grid, topology, its exports).
#include "fuzz_input.h"
#include "hycar/maps/environment.h"
#include "hycar/maps/map_outputs.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const hycar::maps::MapsConfig config = [] {
    auto c = hycar::maps::MapsConfig::load(hycar::config::ConfigFile());
    // The default cap lets a drawing ask for a 2 GiB grid, which is allowed but would take the
    // fuzzer past its heap limit (256 MiB); the check that enforces the cap is the same at
    // 128 MiB, which leaves the rest of the heap to the free space and the topology. At 256 MiB
    // a 248 x 8 m drawing at 1 cm, allowed, went past the heap limit.
    c.grid.max_memory_mib = 128;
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
