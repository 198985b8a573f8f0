// The INI loader with the scenario schema: a scenario file as `hycar run` loads it, every
// section checked against the registry, every value parsed and the cross-key checks run.
#include "fuzz_input.h"
#include "hycar/experiment/experiment_scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto ini = hycar::fuzz::input_file("scenario.ini", data, size);
  hycar::fuzz::expect_result_or_refusal(
      [&] { (void)hycar::experiment::ExperimentScenario::load(ini); });
  return 0;
}
