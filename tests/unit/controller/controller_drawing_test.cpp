// The controller's drawing crosses the ABI as text: what the controller writes, the navigation
// observer reads back, to the millimetre.
#include <catch2/catch.hpp>

#include <string>
#include <utility>
#include <vector>

#include "hycar/controller/controller_drawing.h"

using hycar::controller::ControllerDrawing;

TEST_CASE("Controller drawing: particles and left-out readings survive the text", "[controller]") {
  ControllerDrawing drawing;
  drawing.particles = {{0.1234, -2.5}, {1.0, 0.0}, {-0.0004, 3.9996}};
  drawing.left_out = {{3, 0}, {0, 17}};
  const std::string text = drawing.text();
  CHECK(text.rfind("particles ", 0) == 0);
  CHECK(text.find("\nleft_out 3 0; 0 17;\n") != std::string::npos);

  const ControllerDrawing back = ControllerDrawing::read(text);
  REQUIRE(back.particles.size() == 3);
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(back.particles[i].x == Approx(drawing.particles[i].x).margin(5e-4));
    CHECK(back.particles[i].y == Approx(drawing.particles[i].y).margin(5e-4));
  }
  CHECK(back.left_out == drawing.left_out);
}

TEST_CASE("Controller drawing: nothing to show is no text, and unknown lines are skipped",
          "[controller]") {
  CHECK(ControllerDrawing{}.text().empty());
  const ControllerDrawing none = ControllerDrawing::read("");
  CHECK(none.particles.empty());
  CHECK(none.left_out.empty());
  // A later controller's extra line, and readings without particles.
  const ControllerDrawing some = ControllerDrawing::read("\nhalo 1 2;\nleft_out 5 0;\n");
  CHECK(some.particles.empty());
  CHECK(some.left_out == std::vector<std::pair<int, int>>{{5, 0}});
}
