#include "hycar/config/schema_registry.h"

#include <catch2/catch.hpp>

#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "hycar/config/config_file.h"
#include "hycar/config/section_schema.h"
#include "hycar/core/input_error.h"
#include "hycar/maps/dxf_options.h"
#include "hycar/maps/grid_options.h"
#include "hycar/maps/maps_config.h"
#include "hycar/maps/topo_options.h"

using hycar::InputError;
using hycar::config::ConfigFile;
using hycar::config::KeySpec;
using hycar::config::SchemaRegistry;
using hycar::config::SectionSchemaBase;
using hycar::config::ValueType;
using hycar::maps::DrawingUnit;
using hycar::maps::DxfOptions;
using hycar::maps::GridOptions;
using hycar::maps::MapsConfig;
using hycar::maps::TopoOptions;
using hycar::maps::WallStyle;

namespace {

SchemaRegistry maps_registry() {
  SchemaRegistry r;
  MapsConfig::register_sections(r);
  return r;
}

std::optional<InputError> section_error(const std::string& text) {
  try {
    maps_registry().check_sections(ConfigFile::from_text(text, "r.ini"));
  } catch (const InputError& e) {
    return e;
  }
  return std::nullopt;
}

std::string reference() {
  std::ostringstream out;
  maps_registry().write_reference(out);
  return out.str();
}

// The Markdown table row of `key` in the table of `section`, or "" when there is none.
std::string reference_row(const std::string& ref, const std::string& section,
                          const std::string& key) {
  const auto start = ref.find("## [" + section + "]");
  if (start == std::string::npos)
    return {};
  const auto end = ref.find("## [", start + 1);
  const std::string table = ref.substr(start, end == std::string::npos ? end : end - start);
  const auto row = table.find("\n| `" + key + "` |");
  if (row == std::string::npos)
    return {};
  const auto eol = table.find('\n', row + 1);
  return table.substr(row + 1, eol == std::string::npos ? eol : eol - row - 1);
}

template <class O>
O round_trip(const hycar::config::SectionSchema<O>& schema, const O& options) {
  std::ostringstream out;
  schema.write(out, options);
  INFO("written:\n" << out.str());
  return schema.load(ConfigFile::from_text(out.str(), "written.ini"));
}

void check_same(const DxfOptions& a, const DxfOptions& b) {
  CHECK(a.units == b.units);
  CHECK(a.unitless_as == b.unitless_as);
  CHECK(a.wall_layers == b.wall_layers);
  CHECK(a.centerline_layers == b.centerline_layers);
  CHECK(a.wall_style == b.wall_style);
  CHECK(a.wall_thickness == b.wall_thickness);
  CHECK(a.door_layers == b.door_layers);
  CHECK(a.obstacle_layers == b.obstacle_layers);
  CHECK(a.label_layers == b.label_layers);
  CHECK(a.region_layers == b.region_layers);
  CHECK(a.ignore_layers == b.ignore_layers);
  CHECK(a.hatch_as_obstacles == b.hatch_as_obstacles);
  CHECK(a.arcs_are_doors == b.arcs_are_doors);
  CHECK(a.door_min_width == b.door_min_width);
  CHECK(a.door_max_width == b.door_max_width);
  CHECK(a.snap_tolerance == b.snap_tolerance);
  CHECK(a.arc_tolerance == b.arc_tolerance);
  CHECK(a.max_wall_thickness == b.max_wall_thickness);
  CHECK(a.max_block_depth == b.max_block_depth);
}

void check_same(const GridOptions& a, const GridOptions& b) {
  CHECK(a.resolution == b.resolution);
  CHECK(a.robot_radius == b.robot_radius);
  CHECK(a.margin == b.margin);
  CHECK(a.max_memory_mib == b.max_memory_mib);
}

void check_same(const TopoOptions& a, const TopoOptions& b) {
  CHECK(a.decomposition == b.decomposition);
  CHECK(a.min_region_area == b.min_region_area);
  CHECK(a.convexity_tolerance == b.convexity_tolerance);
}

DxfOptions unusual_dxf() {
  DxfOptions o;
  o.units = DrawingUnit::Mm;
  o.unitless_as = DrawingUnit::Inch;
  o.wall_layers = {"W1", "W2*"};
  o.centerline_layers = {"C?"};
  o.wall_style = WallStyle::Single;
  o.wall_thickness = 0.15;
  o.door_layers = {};
  o.obstacle_layers = {"F*"};
  o.label_layers = {"L"};
  o.region_layers = {"R1", "R2", "R3"};
  o.ignore_layers = {};
  o.hatch_as_obstacles = true;
  o.arcs_are_doors = false;
  o.door_min_width = 0.45;
  o.door_max_width = 1.25;
  o.snap_tolerance = 0;
  o.arc_tolerance = 0.1 + 0.2;  // needs all 17 digits to read back exactly
  o.max_wall_thickness = 0.6;
  o.max_block_depth = 64;
  return o;
}

GridOptions unusual_grid() {
  GridOptions o;
  o.resolution = 1.0 / 3.0;
  o.robot_radius = 0;
  o.margin = 2.5e-7;
  o.max_memory_mib = 1;
  return o;
}

TopoOptions unusual_topo() {
  TopoOptions o;
  o.decomposition = hycar::maps::Decomposition::Rooms;
  o.min_region_area = 0;
  o.convexity_tolerance = 1;
  return o;
}

}  // namespace

TEST_CASE("config: SchemaRegistry keeps schemas in the order added", "[config]") {
  SchemaRegistry r;
  r.add(GridOptions::schema()).add(DxfOptions::schema());
  REQUIRE(r.schemas().size() == 2);
  CHECK(r.schemas()[0]->section() == "grid");
  CHECK(r.schemas()[1]->section() == "dxf");
  const SchemaRegistry m = maps_registry();
  REQUIRE(m.schemas().size() == 3);
  CHECK(m.schemas()[0]->section() == "dxf");
  CHECK(m.schemas()[1]->section() == "grid");
  CHECK(m.schemas()[2]->section() == "topology");
}

TEST_CASE("config: SchemaRegistry accepts the sections it knows, in any case", "[config]") {
  CHECK_FALSE(section_error("").has_value());
  CHECK_FALSE(section_error("[dxf]\n[grid]\n[topology]\n").has_value());
  CHECK_FALSE(section_error("[DXF]\nunits = mm\n[Grid]\n[TOPOLOGY]\n").has_value());
}

TEST_CASE("config: SchemaRegistry names an unknown section and the nearest valid one", "[config]") {
  struct Case {
    std::string text;
    std::string section;
    int line;
    std::string nearest;
  };
  for (const Case& c : std::vector<Case>{{"[gird]\nresolution = 1\n", "gird", 1, "grid"},
                                         {"[grid]\n\n[topolgoy]\n", "topolgoy", 3, "topology"},
                                         {"[dfx]\n", "dfx", 1, "dxf"},
                                         {"[DXF]\n[Gridd]\n", "Gridd", 2, "grid"},
                                         {"[topo]\n", "topo", 1, "topology"}}) {
    INFO(c.text);
    const auto e = section_error(c.text);
    REQUIRE(e.has_value());
    const std::string msg = e->what();
    INFO(msg);
    CHECK_THAT(msg, Catch::StartsWith("r.ini:" + std::to_string(c.line) + ":"));
    CHECK_THAT(msg, Catch::Contains("[" + c.section + "]"));
    CHECK_THAT(msg, Catch::Contains("unknown section"));
    CHECK_THAT(msg, Catch::Contains("did you mean [" + c.nearest + "]"));
  }
}

TEST_CASE("config: SchemaRegistry rejects a section nothing is near", "[config]") {
  const auto e = section_error("[grid]\n[localizer_particles]\n");
  REQUIRE(e.has_value());
  CHECK_THAT(std::string(e->what()), Catch::Contains("[localizer_particles]"));
}

TEST_CASE("config: write_reference lists every key with default, unit and range", "[config]") {
  const std::string ref = reference();
  const SchemaRegistry registry = maps_registry();
  for (const SectionSchemaBase* s : registry.schemas()) {
    INFO("[" << s->section() << "]");
    CHECK_THAT(ref, Catch::Contains("## [" + s->section() + "]\n\n" + s->description()));
    for (const KeySpec& k : s->keys()) {
      INFO(k.name);
      const std::string row = reference_row(ref, s->section(), k.name);
      REQUIRE_FALSE(row.empty());
      CHECK_THAT(row, Catch::Contains("`" + k.default_text + "`"));
      CHECK_THAT(row, Catch::Contains(hycar::config::to_string(k.type)));
      if (!k.unit.empty())
        CHECK_THAT(row, Catch::Contains(" " + k.unit + " "));
      if (k.type == ValueType::Int || k.type == ValueType::Double)
        CHECK_THAT(row, Catch::Contains(k.range.describe()));
      for (const std::string& choice : k.choices)
        CHECK_THAT(row, Catch::Contains(choice));
      CHECK_THAT(row, Catch::Contains(k.description));
    }
  }
}

TEST_CASE("config: the reference states the real defaults and limits", "[config]") {
  const std::string ref = reference();
  const std::string resolution = reference_row(ref, "grid", "resolution");
  CHECK_THAT(resolution,
             Catch::Contains("`0.01`") && Catch::Contains("| m |") && Catch::Contains("> 0"));
  const std::string memory = reference_row(ref, "grid", "max_memory_mib");
  CHECK_THAT(memory, Catch::Contains("`2048`") && Catch::Contains("MiB"));
  const std::string depth = reference_row(ref, "dxf", "max_block_depth");
  CHECK_THAT(depth, Catch::Contains("`16`") && Catch::Contains("[1, 64]"));
  const std::string units = reference_row(ref, "dxf", "units");
  CHECK_THAT(units, Catch::Contains("`auto`") && Catch::Contains("mm") && Catch::Contains("foot"));
  const std::string walls = reference_row(ref, "dxf", "wall_layers");
  CHECK_THAT(walls, Catch::Contains("`WALL*,A-WALL*`"));
  const std::string tolerance = reference_row(ref, "topology", "convexity_tolerance");
  CHECK_THAT(tolerance, Catch::Contains("`0.05`") && Catch::Contains("[0, 1]"));
  // Rows only for declared keys: one per key, nothing invented.
  std::size_t rows = 0;
  for (std::size_t p = ref.find("\n| `"); p != std::string::npos; p = ref.find("\n| `", p + 1))
    ++rows;
  std::size_t keys = 0;
  const SchemaRegistry registry = maps_registry();
  for (const SectionSchemaBase* s : registry.schemas())
    keys += s->keys().size();
  CHECK(rows == keys);
}

// MRPT only strips "//" comments after a value, so write() must keep units and descriptions
// off the value's line for the dump to load back.
TEST_CASE("config: DxfOptions write() loads back to identical options", "[config]") {
  SECTION("defaults") {
    check_same(round_trip(DxfOptions::schema(), DxfOptions{}), DxfOptions{});
  }
  SECTION("every key changed") {
    check_same(round_trip(DxfOptions::schema(), unusual_dxf()), unusual_dxf());
  }
}

TEST_CASE("config: GridOptions write() loads back to identical options", "[config]") {
  SECTION("defaults") {
    check_same(round_trip(GridOptions::schema(), GridOptions{}), GridOptions{});
  }
  SECTION("every key changed") {
    check_same(round_trip(GridOptions::schema(), unusual_grid()), unusual_grid());
  }
}

TEST_CASE("config: TopoOptions write() loads back to identical options", "[config]") {
  SECTION("defaults") {
    check_same(round_trip(TopoOptions::schema(), TopoOptions{}), TopoOptions{});
  }
  SECTION("every key changed") {
    check_same(round_trip(TopoOptions::schema(), unusual_topo()), unusual_topo());
  }
}

TEST_CASE("config: MapsConfig write() passes the section check and loads back", "[config]") {
  MapsConfig c;
  c.dxf = unusual_dxf();
  c.grid = unusual_grid();
  c.topology = unusual_topo();
  std::ostringstream out;
  c.write(out);
  INFO("written:\n" << out.str());
  const ConfigFile file = ConfigFile::from_text(out.str(), "effective.ini");
  CHECK_NOTHROW(maps_registry().check_sections(file));
  const MapsConfig back = MapsConfig::load(file);
  check_same(back.dxf, c.dxf);
  check_same(back.grid, c.grid);
  check_same(back.topology, c.topology);
}
