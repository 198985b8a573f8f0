// The .gridmap and .simplemap loaders: every input is read as both, since MRPT's serialisation
// names its class in the first bytes and a wrong one is refused at once.
#include "fuzz_input.h"
#include "hycar/localizer/rawlog_map.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const hycar::maps::MapsConfig maps = [] {
    auto c = hycar::maps::MapsConfig::load(hycar::config::ConfigFile());
    // As in fuzz_dxf: a grid may take 2 GiB by default, which the fuzzer cannot afford.
    c.grid.max_memory_mib = 256;
    return c;
  }();
  for (const char* name : {"input.gridmap", "input.simplemap"}) {
    const auto file = hycar::fuzz::input_file(name, data, size);
    hycar::fuzz::expect_result_or_capped_refusal(
        [&] { (void)hycar::localizer::load_rawlog_map_unbounded(file, maps, {}); });
  }
  return 0;
}
