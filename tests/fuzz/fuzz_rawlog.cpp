// The rawlog reader, in both of MRPT's formats (the file itself says which).
#include "fuzz_input.h"
#include "hycar/localizer/rawlog_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto rawlog = hycar::fuzz::input_file("input.rawlog", data, size);
  hycar::fuzz::expect_result_or_capped_refusal(
      [&] { (void)hycar::localizer::read_rawlog_unbounded(rawlog, {}); });
  return 0;
}
