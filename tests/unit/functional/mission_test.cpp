#include <catch2/catch.hpp>

#include "hycar/functional/functional_options.h"

using hycar::functional::MissionOptions;
using hycar::functional::MissionOrder;

TEST_CASE("mission: a tour keeps its goals in every run, one_per_run deals them out",
          "[functional]") {
  MissionOptions m;
  m.goals = {"Room 1", "0.5 0.5", "Room 3"};
  CHECK(m.for_run(7).goals == m.goals);
  m.order = MissionOrder::OnePerRun;
  CHECK(m.for_run(0).goals == std::vector<std::string>{"Room 1"});
  CHECK(m.for_run(4).goals == std::vector<std::string>{"0.5 0.5"});
  CHECK(m.for_run(5).goals == std::vector<std::string>{"Room 3"});
  // The run's own mission is a tour of its one goal, so that it is not dealt out again.
  CHECK(m.for_run(5).order == MissionOrder::Tour);
  CHECK(m.for_run(5).for_run(1).goals == std::vector<std::string>{"Room 3"});
}
