// [hycar]: the timing picks the scheduler; keys the timing cannot honour are refused, naming them.
#include <catch2/catch.hpp>

#include <sstream>
#include <string>

#include "hycar/config/config_file.h"
#include "hycar/controller/hycar_options.h"
#include "hycar/controller/scheduler.h"
#include "hycar/core/input_error.h"

using hycar::config::ConfigFile;
using hycar::controller::HycarOptions;
using hycar::controller::Timing;

namespace {

HycarOptions load_text(const std::string& text) {
  const auto file = ConfigFile::from_text(text, "test.ini");
  const HycarOptions options = HycarOptions::schema().load(file);
  options.check(file);
  return options;
}

HycarOptions load_hycar(const std::string& hycar_section) {
  return load_text("[hycar]\n" + hycar_section);
}

}  // namespace

TEST_CASE("hycar options: realtime with its rates", "[controller]") {
  const HycarOptions o =
      load_hycar("timing = realtime\nvital_rate_hz = 50\nlocalizer_rate_hz = 5\n");
  CHECK(o.timing == Timing::Realtime);
  CHECK(o.vital_rate_hz == 50);
  CHECK(o.localizer_rate_hz == 5);
  CHECK(hycar::controller::Scheduler::visibility(o.timing) ==
        hycar::blackboard::Visibility::Immediate);
  CHECK(hycar::controller::Scheduler::visibility(Timing::Lockstep) ==
        hycar::blackboard::Visibility::AtCommit);
  // An effective-config dump lists every key at its value; it loads back.
  std::ostringstream dump;
  HycarOptions::schema().write(dump, o);
  CHECK(load_text(dump.str()).vital_rate_hz == 50);
  CHECK_THROWS_WITH(load_hycar("timing = realtime\nvital_rate_hz = 0\n"),
                    Catch::Contains("vital_rate_hz") && Catch::Contains("out of range"));
}

TEST_CASE("hycar options: a thread configuration the timing cannot honour is refused",
          "[controller]") {
  CHECK_THROWS_WITH(load_hycar("timing = realtime\nthreaded = false\n"),
                    Catch::Contains("[hycar] threaded") && Catch::Contains("own thread"));
  CHECK_THROWS_WITH(
      load_hycar("timing = realtime\nfunctional_period = 5\n"),
      Catch::Contains("[hycar] functional_period") && Catch::Contains("functional_rate_hz"));
  CHECK_THROWS_WITH(load_hycar("timing = realtime\ndeliberative_period = 5\n"),
                    Catch::Contains("[hycar] deliberative_period"));
  CHECK_THROWS_WITH(
      load_hycar("deliberative_rate_hz = 1\n"),
      Catch::Contains("[hycar] deliberative_rate_hz") && Catch::Contains("timing = lockstep"));
  CHECK_THROWS_WITH(load_hycar("timing = lockstep\nvital_rate_hz = 30\n"),
                    Catch::Contains("[hycar] vital_rate_hz"));
  CHECK_THROWS_AS(load_hycar("timing = realtime\nthreaded = false\n"), hycar::InputError);
  // Lock-step keeps its own keys; realtime takes the lock-step ones at their defaults.
  CHECK(load_hycar("threaded = false\nfunctional_period = 3\n").functional_period == 3);
  CHECK(load_hycar("timing = realtime\nfunctional_period = 1\n").timing == Timing::Realtime);
}
