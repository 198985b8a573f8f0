#include <catch2/catch.hpp>

#include "hycar/core/input_error.h"
#include "hycar/maps/drawing_views.h"
#include "hycar/maps/dxf_drawing.h"
#include "hycar/maps/dxf_options.h"
#include "hycar/maps/dxf_writer.h"
#include "support/shell.h"
#include "support/temp_dir.h"

using namespace hycar;
using namespace hycar::maps;
using V = DxfWriter::Vertex;

namespace {

// A w x h m room of single-line walls at (x, 0), with its label.
void draw_room(DxfWriter& w, double x, double width, double height, const std::string& name) {
  w.polyline("WALL", {V{x, 0}, V{x + width, 0}, V{x + width, height}, V{x, height}}, true);
  w.text("LABEL", x + width / 2, height / 2, 0.2, name);
}

DxfDrawing read_sheet(const std::function<void(DxfWriter&)>& draw, const DxfOptions& o = {}) {
  test::TempDir dir;
  DxfWriter w(6);
  draw(w);
  w.save(dir.file("sheet.dxf"));
  return read_dxf(dir.file("sheet.dxf"), o);
}

}  // namespace

TEST_CASE("separate drawings of one file are its views, in reading order", "[maps][views]") {
  const DxfDrawing d = read_sheet(
      [](DxfWriter& w) {
        draw_room(w, 0, 10, 8, "Ground");
        draw_room(w, 20, 10, 8, "First");
      },
      [] {
        DxfOptions o;
        o.view = 2;
        return o;
      }());
  // The second floor alone is kept.
  REQUIRE(d.labels.size() == 1);
  CHECK(d.labels.front().text == "First");
  CHECK(d.view == 2);
  const auto views = find_views(read_sheet(
      [](DxfWriter& w) {
        draw_room(w, 0, 10, 8, "Ground");
        draw_room(w, 20, 10, 8, "First");
      },
      [] {
        DxfOptions o;
        o.view = 1;
        return o;
      }()));
  CHECK(views.size() == 1);  // once one is chosen, the drawing holds it only
}

TEST_CASE("views of like size are refused in one line that lists them", "[maps][views]") {
  try {
    read_sheet([](DxfWriter& w) {
      draw_room(w, 0, 10, 8, "Ground");
      draw_room(w, 20, 10, 8, "First");
    });
    FAIL("no refusal");
  } catch (const InputError& e) {
    const std::string m = e.what();
    CHECK_THAT(m, Catch::Contains("2 separate drawings") && Catch::Contains("--view"));
    CHECK_THAT(m, Catch::Contains("10.0 x 8.0 m at (0.0, 0.0)") &&
                      Catch::Contains("10.0 x 8.0 m at (20.0, 0.0)"));
    CHECK(m.find('\n') == std::string::npos);
  }
}

TEST_CASE("the largest view is converted when it is twice the next, with a warning",
          "[maps][views]") {
  const DxfDrawing d = read_sheet([](DxfWriter& w) {
    draw_room(w, 0, 4, 3, "Shed");
    draw_room(w, 10, 12, 8, "House");
  });
  REQUIRE(d.labels.size() == 1);
  CHECK(d.labels.front().text == "House");
  CHECK(d.view == 1);  // its top edge is the higher: the first row of the sheet
  CHECK(std::any_of(d.warnings.begin(), d.warnings.end(), [](const std::string& s) {
    return s.find("converting the largest, 1") != std::string::npos;
  }));
}

TEST_CASE("one building is one view, whatever stands apart inside its extent", "[maps][views]") {
  // A free-standing partition 2 m from any wall and a column in the middle of the room.
  const DxfDrawing d = read_sheet([](DxfWriter& w) {
    draw_room(w, 0, 12, 8, "Hall");
    w.line("WALL", 4, 2, 4, 6);
    w.polyline("WALL", {V{8, 4}, V{8.3, 4}, V{8.3, 4.3}, V{8, 4.3}}, true);
  });
  CHECK(d.view == 0);
  CHECK(find_views(d).size() == 1);
  CHECK(d.walls.size() + d.centerline_walls.size() == 3);
}

TEST_CASE("a view number past the file's views is refused naming [dxf] view", "[maps][views]") {
  DxfOptions o;
  o.view = 3;
  CHECK_THROWS_WITH(read_sheet(
                        [](DxfWriter& w) {
                          draw_room(w, 0, 10, 8, "Ground");
                          draw_room(w, 20, 10, 8, "First");
                        },
                        o),
                    Catch::Contains("[dxf] view") && Catch::Contains("holds 2 views"));
}

TEST_CASE("an axis grid drawn over the plan on a layer of unknown name is no wall",
          "[maps][views]") {
  // A 1 m module grid on layer MODULE over a 10 x 8 m room on layer 0 (both of unknown name),
  // and over a second drawing 2 m to the right: the grid would join them into one.
  const DxfDrawing d = read_sheet([](DxfWriter& w) {
    w.polyline("0", {V{0, 0}, V{10, 0}, V{10, 8}, V{0, 8}}, true);
    w.polyline("0", {V{12, 0}, V{14, 0}, V{14, 2}, V{12, 2}}, true);
    for (int k = -1; k <= 15; ++k)
      w.line("MODULE", k, -1, k, 9);
    for (int k = -1; k <= 9; ++k)
      w.line("MODULE", -1, k, 15, k);
  });
  CHECK(std::none_of(d.walls.begin(), d.walls.end(),
                     [](const Path& p) { return p.layer == "MODULE"; }));
  CHECK(std::any_of(d.warnings.begin(), d.warnings.end(),
                    [](const std::string& s) { return s.find("axis grid") != std::string::npos; }));
}

TEST_CASE("hycar maps --views lists the views and converts nothing, --view picks one",
          "[maps][views][cli]") {
  test::TempDir dir;
  DxfWriter w(6);
  draw_room(w, 0, 10, 8, "Ground");
  draw_room(w, 20, 10, 8, "First");
  w.save(dir.file("sheet.dxf"));
  const std::string hycar = std::string(HYCAR_TOOLS_DIR) + "/hycar";
  const auto dxf = test::shell_quote(dir.file("sheet.dxf").string());
  const auto out = dir.file("out");
  const auto listed = test::run_shell(
      hycar + " maps " + dxf + " --views -o " + test::shell_quote(out.string()), dir.file("log1"));
  CHECK(listed.exit_code == 0);
  CHECK_THAT(listed.output, Catch::Contains("2 separate drawings") &&
                                Catch::Contains("view 2  10.0 x 8.0 m at (20.0, 0.0)"));
  CHECK_FALSE(std::filesystem::exists(out));
  const auto refused = test::run_shell(
      hycar + " maps " + dxf + " -o " + test::shell_quote(out.string()), dir.file("log2"));
  CHECK(refused.exit_code == 2);
  CHECK(test::count_lines(refused.output) == 1);
  const auto second = test::run_shell(
      hycar + " maps " + dxf + " --view 2 -o " + test::shell_quote(out.string()), dir.file("log3"));
  CHECK(second.exit_code == 0);
  CHECK_THAT(second.output, Catch::Contains("First"));
}

TEST_CASE("a largest view showing fewer doors than another is refused, not taken for the plan",
          "[maps][views]") {
  // A sheet with a house's plan (10 x 8 m, a door swing in its partition) and its elevation
  // drawn larger beside it (30 x 8 m of lines, no door).
  const auto sheet = [](DxfWriter& w) {
    draw_room(w, 0, 10, 8, "Plan");
    w.line("WALL", 5, 0, 5, 3);
    w.line("WALL", 5, 3.9, 5, 8);
    w.arc("WALL", 5, 3, 0.9, 90, 180);
    draw_room(w, 20, 30, 8, "Elevation");
  };
  CHECK_THROWS_WITH(read_sheet(sheet),
                    Catch::Contains("section or an elevation") && Catch::Contains("1 doors"));
  DxfOptions o;
  o.view = 1;
  CHECK(read_sheet(sheet, o).labels.front().text == "Plan");
}
