#pragma once

#include <cstdint>

namespace hycar {

// Per-module generators drawn from one run seed, so that adding a draw in one module does not
// shift every other module's numbers: splitmix64 of the pair, well spread, cheap and the same on
// every platform.
inline std::uint64_t module_seed(std::uint64_t run_seed, std::uint64_t module) {
  std::uint64_t z = run_seed * 0x9E3779B97F4A7C15ull + module + 0x632BE59BD9B4E019ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace hycar
