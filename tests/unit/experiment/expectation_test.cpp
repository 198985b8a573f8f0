#include <catch2/catch.hpp>

#include <fstream>

#include "hycar/config/config_file.h"
#include "hycar/core/input_error.h"
#include "hycar/experiment/batch.h"
#include "hycar/experiment/expectation.h"
#include "support/temp_dir.h"

using namespace hycar;
using Catch::Matchers::Contains;
using experiment::Expectation;

namespace {

Expectation load_expectation(const std::string& text) {
  const auto e = Expectation::load(config::ConfigFile::from_text(text, "x.ini"));
  REQUIRE(e);
  return *e;
}

std::string expectation_error(const std::string& text) {
  try {
    Expectation::load(config::ConfigFile::from_text(text, "x.ini"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("[expect] bounds: each must hold and each metric be there", "[experiment][expect]") {
  const auto e = load_expectation(
      "[expect]\nmetrics = nav_success >= 1, fault_k_recover_cycles <= 200\n"
      "min_success_share = 0.9\n");
  CHECK(e.bounds.size() == 2);
  CHECK(e.min_success_share == 0.9);
  CHECK(e.missed({{"nav_success", 1}, {"fault_k_recover_cycles", 200}}).empty());
  const auto missed = e.missed({{"nav_success", 0}});
  REQUIRE(missed.size() == 2);
  CHECK_THAT(missed[0], Contains("nav_success >= 1") && Contains("got 0"));
  CHECK_THAT(missed[1], Contains("no such metric"));
  CHECK(e.missed({{"nav_success", 1}, {"fault_k_recover_cycles", 201}}).size() == 1);
  CHECK_FALSE(Expectation::load(config::ConfigFile::from_text("[run]\ncycles = 3\n")));
}

TEST_CASE("[expect] refuses what is not a bound", "[experiment][expect]") {
  CHECK_THAT(expectation_error("[expect]\nmetrics = nav_success = 1\n"),
             Contains("[expect] metrics"));
  CHECK_THAT(expectation_error("[expect]\nmetrics = nav_success >= one\n"),
             Contains("[expect] metrics"));
  CHECK_THAT(expectation_error("[expect]\nmetrics = nav_success >= 1 2\n"),
             Contains("[expect] metrics"));
  CHECK_THAT(expectation_error("[expect]\nmin_success_share = 0.5\n"),
             Contains("at least one bound"));
  CHECK_THAT(expectation_error("[expect]\nmetrics = a >= 1\nmin_success_share = 2\n"),
             Contains("[expect] min_success_share"));
}

TEST_CASE("a batch passes when enough runs met the outcome, rounding the share up",
          "[experiment][expect]") {
  test::TempDir dir;
  const auto write_run = [&](int i, double success) {
    const auto run = experiment::batch_run_dir(dir.path(), i);
    std::filesystem::create_directories(run);
    std::ofstream(run / "metrics.json") << "{\"metrics\": {\"nav_success\": " << success << "}}";
  };
  for (int i = 0; i < 9; ++i)
    write_run(i, 1);
  write_run(9, 0);
  const auto e =
      load_expectation("[expect]\nmetrics = nav_success >= 1\nmin_success_share = 0.9\n");
  const auto v = experiment::judge_batch(e, dir.path(), 10);
  CHECK(v.met == 9);
  CHECK(v.needed == 9);
  CHECK(v.pass);
  REQUIRE(v.missed.count(9));
  // 0.9 of 11 runs is 10: the missing run 10 fails the batch.
  const auto eleven = experiment::judge_batch(e, dir.path(), 11);
  CHECK(eleven.needed == 10);
  CHECK_FALSE(eleven.pass);
  CHECK_THAT(eleven.missed.at(10).front(), Contains("did not finish"));
  std::ostringstream text;
  experiment::print_verdict(text, v);
  CHECK_THAT(text.str(), Contains("9 of 10 runs met [expect] (needed 9): pass"));
}
