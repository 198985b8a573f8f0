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

TEST_CASE("a header whose unit makes no building is overruled by the doors and the size",
          "[maps][units]") {
  // Five floors of a school side by side, 539 x 198 units with door swings of radius 0.9, its
  // header saying mm: 0.5 m across, no door. In metres 539 m and every swing a door.
  const std::vector<double> swings(40, 0.9);
  const auto school =
      overrule_header(DrawingUnit::Mm, {.width = 539, .height = 198, .openings = swings});
  REQUIRE(school);
  CHECK(school->unit == DrawingUnit::M);
  CHECK_THAT(school->reason, Contains("the header says millimetres") && Contains("40 are"));
  // An event layout 467 x 275 units with no door, its header saying mm: 0.47 m across. Of the
  // units that make it 3-1000 m across, decimetres come nearest a typical building.
  const auto hall = overrule_header(DrawingUnit::Mm, {.width = 467, .height = 275});
  REQUIRE(hall);
  CHECK(hall->unit == DrawingUnit::Dm);
}

TEST_CASE("a header that makes a place of any size stands, unless many doors say otherwise",
          "[maps][units]") {
  // The Trinity arena: 248 units in cm, 2.5 m across, with 4 doors of 24 cm for an 8 cm robot.
  CHECK_FALSE(overrule_header(DrawingUnit::Cm,
                              {.width = 248, .height = 248, .openings = {24, 24, 24, 24}}));
  // One stray line makes a drawing in metres 56 km wide: no evidence against the header.
  CHECK_FALSE(overrule_header(DrawingUnit::M, {.width = 56000, .height = 40000}));
  // A house drawn in mm with a header saying inches: 12 doors of 900 units, 300 m across in
  // inches and no door; in mm 11.8 m and all of them doors.
  const std::vector<double> doors(12, 900);
  const auto mm =
      overrule_header(DrawingUnit::Inch, {.width = 11800, .height = 9000, .openings = doors});
  REQUIRE(mm);
  CHECK(mm->unit == DrawingUnit::Mm);
  // With only 4 such doors the header stands.
  CHECK_FALSE(overrule_header(DrawingUnit::Inch,
                              {.width = 11800, .height = 9000, .openings = {900, 900, 900, 900}}));
}
