#include <catch2/catch.hpp>

#include <fstream>

#include "hycar/core/input_error.h"
#include "hycar/maps/dxf_drawing.h"
#include "hycar/maps/dxf_options.h"
#include "hycar/maps/dxf_writer.h"
#include "hycar/maps/polygon_map.h"
#include "support/blueprints.h"
#include "support/temp_dir.h"
#include "support/write_file.h"

using namespace hycar;
using namespace hycar::maps;
using Catch::Matchers::Contains;

namespace {

std::string dxf_error(const std::filesystem::path& p, const DxfOptions& o = {}) {
  try {
    read_dxf(p, o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

double free_area_of(const std::filesystem::path& p, const DxfOptions& o = {}) {
  return PolygonMap::from_drawing(read_dxf(p, o), o).free_area();
}

}  // namespace

TEST_CASE("every supported unit converts to metres", "[maps][dxf]") {
  test::TempDir dir;
  struct Case {
    DrawingUnit unit;
    int code;
    double per_m;
  };
  const Case cases[] = {{DrawingUnit::Mm, 4, 1000.0},
                        {DrawingUnit::Cm, 5, 100.0},
                        {DrawingUnit::M, 6, 1.0},
                        {DrawingUnit::Inch, 1, 1.0 / 0.0254},
                        {DrawingUnit::Foot, 2, 1.0 / 0.3048}};
  for (const auto& c : cases) {
    const auto path = dir.file(name_of(c.unit) + ".dxf");
    test::write_two_rooms(path, {.units_per_m = c.per_m, .insunits = c.code});
    const DxfDrawing d = read_dxf(path, {});
    CHECK(d.units == c.unit);
    CHECK(free_area_of(path) == Approx(test::kTwoRoomsFreeArea).epsilon(1e-6));
  }
}

TEST_CASE("units come from the config when the file declares none or is overridden",
          "[maps][dxf]") {
  test::TempDir dir;
  const auto path = dir.file("cm_undeclared.dxf");
  test::write_two_rooms(path, {.units_per_m = 100.0, .insunits = -1});
  DxfOptions o;
  o.unitless_as = DrawingUnit::Cm;
  const DxfDrawing d = read_dxf(path, o);
  CHECK(d.units == DrawingUnit::Cm);
  REQUIRE(!d.warnings.empty());
  CHECK_THAT(d.warnings.front(), Contains("$INSUNITS"));
  CHECK(free_area_of(path, o) == Approx(test::kTwoRoomsFreeArea).epsilon(1e-6));

  const auto mm = dir.file("mm.dxf");
  test::write_two_rooms(mm, {.units_per_m = 100.0, .insunits = 4});
  DxfOptions forced;
  forced.units = DrawingUnit::Cm;
  CHECK(free_area_of(mm, forced) == Approx(test::kTwoRoomsFreeArea).epsilon(1e-6));
}

TEST_CASE("unsupported $INSUNITS is refused by name", "[maps][dxf][bad-input]") {
  test::TempDir dir;
  const auto path = dir.file("miles.dxf");
  test::write_two_rooms(path, {.insunits = 3});
  const std::string e = dxf_error(path);
  CHECK_THAT(e, Contains("miles.dxf") && Contains("$INSUNITS") && Contains("code 3"));
}

TEST_CASE("blocks expand with scale, rotation, nesting and layer-0 inheritance", "[maps][dxf]") {
  test::TempDir dir;
  const auto path = dir.file("blocks.dxf");
  DxfWriter w(6);
  using V = DxfWriter::Vertex;
  // A 1 m square room outline drawn on layer 0, so it takes the layer of whoever inserts it.
  w.begin_block("CELL", 0.0, 0.0);
  w.polyline("0", {V{0, 0}, V{1, 0}, V{1, 1}, V{0, 1}}, true);
  w.polyline("0", {V{0.1, 0.1}, V{0.9, 0.1}, V{0.9, 0.9}, V{0.1, 0.9}}, true);
  w.end_block();
  w.begin_block("PAIR", 0.0, 0.0);
  w.insert("0", "CELL", 0.0, 0.0, 1.0, 1.0, 0.0);
  w.insert("0", "CELL", 3.0, 0.0, 1.0, 1.0, 0.0);
  w.end_block();
  // Scaled 2x and turned 90 degrees: each cell's interior becomes 1.6 m x 1.6 m.
  w.insert("WALLS", "PAIR", 10.0, 10.0, 2.0, 2.0, 90.0);
  w.save(path);

  const DxfDrawing d = read_dxf(path, {});
  REQUIRE(d.walls.size() == 4);
  const PolygonMap map = PolygonMap::from_drawing(d, {});
  CHECK(map.free_space().size() == 2);
  CHECK(map.free_area() == Approx(2 * 1.6 * 1.6).epsilon(1e-9));
  // Rotated by 90 degrees about the insertion point: the cells now stack along y.
  CHECK(map.is_free({9.0, 11.0}));
  CHECK(map.is_free({9.0, 17.0}));
  CHECK_FALSE(map.is_free({11.0, 11.0}));
}

TEST_CASE("a block that inserts itself is refused, not followed forever",
          "[maps][dxf][bad-input]") {
  test::TempDir dir;
  const auto path = dir.file("recursive.dxf");
  // The writer refuses to make such a file, so one block is renamed after writing.
  DxfWriter w(6);
  w.begin_block("LOOX", 0.0, 0.0);
  w.line("0", 0, 0, 1, 0);
  w.end_block();
  w.begin_block("LOOP", 0.0, 0.0);
  w.line("0", 0, 0, 1, 0);
  w.insert("0", "LOOX", 1.0, 0.0, 1.0, 1.0, 0.0);
  w.end_block();
  w.insert("WALLS", "LOOP", 0.0, 0.0, 1.0, 1.0, 0.0);
  w.save(path);
  std::ifstream in(path, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  for (auto at = text.find("LOOX"); at != std::string::npos; at = text.find("LOOX")) {
    text.replace(at, 4, "LOOP");
  }
  test::write_file(path, text);
  CHECK_THAT(dxf_error(path), Contains("LOOP") && Contains("max_block_depth"));
}

TEST_CASE("polyline bulges become arcs", "[maps][dxf]") {
  test::TempDir dir;
  const auto path = dir.file("bulge.dxf");
  DxfWriter w(6);
  using V = DxfWriter::Vertex;
  // A 2 x 1 m room whose right side is a half circle of radius 0.5 m (bulge 1 = 180 degrees).
  w.polyline("WALLS", {V{0, 0}, V{2, 0, 1.0}, V{2, 1}, V{0, 1}}, true);
  w.polyline("WALLS", {V{-0.1, -0.1}, V{2, -0.1, 1.0}, V{2, 1.1}, V{-0.1, 1.1}}, true);
  w.save(path);
  DxfOptions o;
  o.arc_tolerance = 0.0005;
  const double expected = 2.0 + 3.14159265358979 * 0.25 / 2;
  CHECK(free_area_of(path, o) == Approx(expected).epsilon(0.002));
}

TEST_CASE("labels come from TEXT and MTEXT on label layers only", "[maps][dxf]") {
  test::TempDir dir;
  const auto path = dir.file("labels.dxf");
  test::write_two_rooms(path, {});
  const DxfDrawing d = read_dxf(path, {});
  REQUIRE(d.labels.size() == 2);
  CHECK(d.labels[0].text == "Room A");
  CHECK(d.labels[1].text == "Room B");  // MTEXT formatting codes stripped
  CHECK(d.labels[0].position.x == Approx(1.0));
}

TEST_CASE("hatches are ignored unless asked for", "[maps][dxf]") {
  test::TempDir dir;
  const auto path = dir.file("hatch.dxf");
  DxfWriter w(6);
  using V = DxfWriter::Vertex;
  w.polyline("WALLS", {V{0, 0}, V{3, 0}, V{3, 3}, V{0, 3}}, true);
  w.polyline("WALLS", {V{-0.1, -0.1}, V{3.1, -0.1}, V{3.1, 3.1}, V{-0.1, 3.1}}, true);
  w.hatch_rectangle("FILL", 1, 1, 2, 2);
  w.save(path);
  DxfOptions o;
  o.ignore_layers.clear();
  o.obstacle_layers = {"FILL"};
  CHECK(free_area_of(path, o) == Approx(9.0));
  o.hatch_as_obstacles = true;
  CHECK(free_area_of(path, o) == Approx(8.0));
}

TEST_CASE("broken files are named for what is wrong with them", "[maps][dxf][bad-input]") {
  test::TempDir dir;
  SECTION("missing") {
    CHECK_THAT(dxf_error(dir.file("nope.dxf")), Contains("does not exist"));
  }
  SECTION("empty") {
    test::write_file(dir.file("empty.dxf"), "");
    CHECK_THAT(dxf_error(dir.file("empty.dxf")), Contains("empty.dxf") && Contains("empty"));
  }
  SECTION("not a DXF") {
    test::write_file(dir.file("notes.dxf"), "hello world\nthis is not a drawing\n");
    CHECK_THAT(dxf_error(dir.file("notes.dxf")), Contains("not a DXF"));
  }
  SECTION("binary DXF") {
    test::write_file(dir.file("bin.dxf"), std::string("AutoCAD Binary DXF\r\n\x1a\0", 22) + "xxxx");
    CHECK_THAT(dxf_error(dir.file("bin.dxf")), Contains("binary DXF"));
  }
  SECTION("truncated") {
    const auto whole = dir.file("whole.dxf");
    test::write_two_rooms(whole, {});
    std::ifstream in(whole, std::ios::binary);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    test::write_file(dir.file("cut.dxf"), text.substr(0, text.size() / 2));
    CHECK_THAT(dxf_error(dir.file("cut.dxf")), Contains("truncated"));
  }
  SECTION("no wall geometry") {
    DxfWriter w(6);
    w.text("LABELS", 0, 0, 1, "just a label");
    w.line("SOMETHING", 0, 0, 1, 1);
    w.save(dir.file("nowalls.dxf"));
    // With the patterns alone the line is on no wall layer; inferred, it is the only wall.
    DxfOptions fixed;
    fixed.layer_roles = LayerRoleMode::Patterns;
    CHECK_THAT(dxf_error(dir.file("nowalls.dxf"), fixed),
               Contains("no usable wall geometry") && Contains("SOMETHING"));
    CHECK(read_dxf(dir.file("nowalls.dxf"), DxfOptions{}).walls.size() == 1);
    DxfWriter points(6);
    points.text("LABELS", 0, 0, 1, "just a label");
    points.point("SOMETHING", 1, 1);
    points.save(dir.file("points.dxf"));
    CHECK_THAT(dxf_error(dir.file("points.dxf")),
               Contains("no usable wall geometry") && Contains("SOMETHING (1)"));
  }
  SECTION("walls that enclose nothing") {
    DxfWriter w(6);
    w.line("WALLS", 0, 0, 5, 0);
    w.line("WALLS", 5, 0, 5, 5);
    w.save(dir.file("open.dxf"));
    try {
      PolygonMap::from_drawing(read_dxf(dir.file("open.dxf"), {}), {});
      FAIL("no error");
    } catch (const InputError& e) {
      CHECK_THAT(e.what(), Contains("open.dxf") && Contains("enclose no free space"));
    }
  }
}

namespace {

// Extent of the map read from a house drawing, in metres.
std::pair<double, double> extent_of(const std::filesystem::path& p, const DxfOptions& o = {}) {
  const PolygonMap map = PolygonMap::from_drawing(read_dxf(p, o), o);
  return {map.max_corner().x - map.min_corner().x, map.max_corner().y - map.min_corner().y};
}

// The file's text with a $DWGCODEPAGE header variable added, as CAD programs write it.
void declare_codepage(const std::filesystem::path& p, const std::string& codepage) {
  std::ifstream in(p, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  const auto at = text.find("$ACADVER");
  REQUIRE(at != std::string::npos);
  text.insert(text.rfind("  9\n", at), "  9\n$DWGCODEPAGE\n  3\n" + codepage + "\n");
  test::write_file(p, text);
}

}  // namespace

TEST_CASE("a plan without $INSUNITS is read in the unit its size and doors say", "[maps][dxf]") {
  test::TempDir dir;
  struct Case {
    DrawingUnit unit;
    double per_m;
    int insunits;
    const char* said;
  };
  const Case cases[] = {{DrawingUnit::Mm, 1000.0, -1, "12000 x 9000 units, read as millimetres"},
                        {DrawingUnit::Mm, 1000.0, 0, "read as millimetres (12 x 9 m)"},
                        {DrawingUnit::M, 1.0, -1, "read as metres"},
                        {DrawingUnit::Cm, 100.0, -1, "read as centimetres"},
                        {DrawingUnit::Inch, 1 / 0.0254, -1, "1 of 1 door openings"},
                        {DrawingUnit::Foot, 1 / 0.3048, 0, "read as feet"}};
  for (const auto& c : cases) {
    INFO(name_of(c.unit) << ", $INSUNITS " << c.insunits);
    const auto path = dir.file("house.dxf");
    test::write_house(path, {.units_per_m = c.per_m, .insunits = c.insunits});
    const DxfDrawing d = read_dxf(path, {});
    CHECK(d.units == c.unit);
    REQUIRE(d.warnings.size() == 1);
    CHECK_THAT(d.warnings.front(), Contains("no $INSUNITS") && Contains(c.said));
    const auto [w, h] = extent_of(path);
    CHECK(w == Approx(test::kHouseWidth).epsilon(1e-9));
    CHECK(h == Approx(test::kHouseHeight).epsilon(1e-9));
    CHECK(free_area_of(path) == Approx(test::kHouseFreeArea).epsilon(1e-9));
  }
}

TEST_CASE("explicit units win over $INSUNITS and the guess", "[maps][dxf]") {
  test::TempDir dir;
  const auto path = dir.file("house_cm.dxf");
  test::write_house(path, {.units_per_m = 100.0, .insunits = -1});
  DxfOptions o;
  o.units = DrawingUnit::Mm;  // wrong on purpose: the drawing is 1.2 m across in mm
  const DxfDrawing d = read_dxf(path, o);
  CHECK(d.units == DrawingUnit::Mm);
  CHECK(d.warnings.empty());
  CHECK(extent_of(path, o).first == Approx(1.2));
}

TEST_CASE("a plan no unit makes a building of is refused by name", "[maps][dxf][bad-input]") {
  test::TempDir dir;
  const auto path = dir.file("tiny.dxf");
  DxfWriter w(-1);
  using V = DxfWriter::Vertex;
  w.polyline("WALLS", {V{0, 0}, V{1, 0}, V{1, 0.5}, V{0, 0.5}}, true);
  w.polyline("WALLS", {V{0.1, 0.1}, V{0.9, 0.1}, V{0.9, 0.4}, V{0.1, 0.4}}, true);
  w.save(path);
  CHECK_THAT(dxf_error(path),
             Contains("tiny.dxf") && Contains("1 x 0.5 units") && Contains("[dxf] units"));
  DxfOptions o;
  o.units = DrawingUnit::M;
  CHECK_NOTHROW(read_dxf(path, o));
}

TEST_CASE("layer names in a code page are decoded or escaped, never crash", "[maps][dxf][text]") {
  test::TempDir dir;
  const auto path = dir.file("wand.dxf");
  struct Case {
    const char* raw;
    const char* codepage;  // "" writes none
    const char* shown;
  };
  const Case cases[] = {{"T\xFCr", "", "T\\xFCr"},
                        {"T\xFCr", "ANSI_1252", "T\xC3\xBCr"},
                        {"\x95\xC7", "", "\\x95\\xC7"},
                        {"\x95\xC7", "ANSI_932", "\xE5\xA3\x81"}};
  for (const auto& c : cases) {
    INFO(c.shown << " " << c.codepage);
    test::write_house(path, {.wall_layer = c.raw});
    if (*c.codepage)
      declare_codepage(path, c.codepage);
    // Only the patterns, which name no such layer: the message shows the name as it can be read.
    DxfOptions fixed;
    fixed.layer_roles = LayerRoleMode::Patterns;
    CHECK_THAT(dxf_error(path, fixed),
               Contains("no usable wall geometry") && Contains(std::string(c.shown) + " (4)"));
    DxfOptions o;
    o.wall_layers = {"*"};
    const DxfDrawing d = read_dxf(path, o);
    CHECK(d.walls.size() == 4);
    CHECK(d.entities_by_layer.count(c.shown) == 1);
  }
  // With roles inferred, 壁 decoded from Shift-JIS is a wall layer by its name.
  test::write_house(path, {.wall_layer = "\x95\xC7"});
  declare_codepage(path, "ANSI_932");
  const DxfDrawing inferred = read_dxf(path, DxfOptions{});
  CHECK(inferred.walls.size() == 4);
  REQUIRE(inferred.layer_roles.size() == 3);
  CHECK(inferred.layer_roles.front().describe() == "DOORS: doors (pattern DOOR*); 1 LINE");
  CHECK(inferred.layer_roles[1].describe() == "LABELS: labels (pattern LABEL*); 2 TEXT");
  CHECK(inferred.layer_roles.back().describe() ==
        "\xE5\xA3\x81: walls (name: \xE5\xA3\x81); 4 POLYLINE");
  // Patterns match the name as shown: a glob through the escape, or the decoded word.
  test::write_house(path, {.wall_layer = "T\xFCr"});
  DxfOptions glob;
  glob.wall_layers = {"T*r"};
  CHECK(read_dxf(path, glob).walls.size() == 4);
  declare_codepage(path, "ANSI_1252");
  DxfOptions word;
  word.wall_layers = {"t\xC3\xBCr"};
  CHECK(read_dxf(path, word).walls.size() == 4);
}
