#include <catch2/catch.hpp>

#include <atomic>
#include <stdexcept>
#include <vector>

#include "hycar/core/parallel_for.h"

TEST_CASE("parallel_for: every index runs once, whatever the number of jobs", "[core]") {
  for (const int jobs : {0, 1, 3, 50}) {
    INFO("jobs " << jobs);
    std::vector<std::atomic<int>> runs(20);
    hycar::parallel_for(20, jobs, [&](int i) { ++runs[static_cast<std::size_t>(i)]; });
    for (const auto& r : runs)
      CHECK(r == 1);
  }
  int none = 0;
  hycar::parallel_for(0, 2, [&](int) { ++none; });
  CHECK(none == 0);
}

TEST_CASE("parallel_for: an item's exception reaches the caller after the others ran", "[core]") {
  std::atomic<int> ran{0};
  CHECK_THROWS_WITH(hycar::parallel_for(10, 2,
                                        [&](int i) {
                                          ++ran;
                                          if (i == 3)
                                            throw std::runtime_error("item 3 failed");
                                        }),
                    "item 3 failed");
  CHECK(ran == 10);
}
