#include "hycar/maps/units_guess.h"

#include <catch2/catch.hpp>

using namespace hycar::maps;
using Catch::Matchers::Contains;

TEST_CASE("the unit guess makes a building of the extent", "[maps][units]") {
  // 12.4 x 9.8 m in mm: 124 m in cm is a building too, but far from a typical one.
  const auto mm = guess_units({.width = 12400, .height = 9800});
  REQUIRE(mm);
  CHECK(mm->unit == DrawingUnit::Mm);
  CHECK_THAT(mm->reason,
             Contains("12400 x 9800 units") && Contains("millimetres") && Contains("12.4 x 9.8 m"));
  // 65 km in metres, the house: only mm makes it a building.
  const auto only = guess_units({.width = 65000, .height = 40000});
  REQUIRE(only);
  CHECK(only->unit == DrawingUnit::Mm);
  CHECK_THAT(only->reason, Contains("only unit"));
  const auto m = guess_units({.width = 12, .height = 9});
  REQUIRE(m);
  CHECK(m->unit == DrawingUnit::M);
}

TEST_CASE("door widths decide between plausible units", "[maps][units]") {
  // 480 x 360: a 12 m house in inches, a 4.8 m one in cm or a 146 m one in feet.
  const auto inch = guess_units({.width = 480, .height = 360, .openings = {36, 32, 30}});
  REQUIRE(inch);
  CHECK(inch->unit == DrawingUnit::Inch);
  CHECK_THAT(inch->reason, Contains("3 of 3 door openings"));
  // 40 x 30: a 12 m house in feet; without its 3 ft doors it would read as 40 m in metres.
  CHECK(guess_units({.width = 40, .height = 30})->unit == DrawingUnit::M);
  const auto foot = guess_units({.width = 40, .height = 30, .openings = {3, 2.5}});
  REQUIRE(foot);
  CHECK(foot->unit == DrawingUnit::Foot);
  // 1240 x 900 in cm: inches would give 31 m, as plausible by size; 90 cm doors decide.
  CHECK(guess_units({.width = 1240, .height = 900, .openings = {90}})->unit == DrawingUnit::Cm);
}

TEST_CASE("no unit is guessed for what is no building in any unit", "[maps][units]") {
  CHECK_FALSE(guess_units({.width = 1, .height = 0.5}));    // 1 m at most, even in metres
  CHECK_FALSE(guess_units({.width = 5e8, .height = 1e8}));  // 500 km even in mm
  CHECK_FALSE(guess_units({.width = 0, .height = 0}));
}
