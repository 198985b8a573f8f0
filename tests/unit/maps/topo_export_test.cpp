#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <set>

#include "hycar/maps/dxf_writer.h"
#include "hycar/maps/environment.h"
#include "hycar/maps/map_outputs.h"
#include "hycar/maps/topo_export.h"
#include "support/blueprints.h"
#include "support/temp_dir.h"

using namespace hycar;
using namespace hycar::maps;
using nlohmann::json;

namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

bool is_point(const json& j) {
  return j.is_array() && j.size() == 2 && j[0].is_number() && j[1].is_number();
}

// The hycar-topo format as the README documents it.
void check_schema(const json& j) {
  REQUIRE(j.at("format") == "hycar-topo");
  REQUIRE(j.at("version") == 1);
  REQUIRE(j.at("units") == "m");
  REQUIRE(j.at("source").is_string());
  REQUIRE(j.at("robot_radius").is_number());
  const json& g = j.at("grid");
  for (const char* k : {"resolution", "x_min", "y_min"})
    REQUIRE(g.at(k).is_number());
  for (const char* k : {"width", "height"})
    REQUIRE(g.at(k).is_number_integer());
  const auto n = j.at("regions").size();
  for (std::size_t i = 0; i < n; ++i) {
    const json& r = j["regions"][i];
    REQUIRE(r.at("id") == i);
    REQUIRE(r.at("label").is_string());
    REQUIRE(r.at("room").is_number_integer());
    REQUIRE(r.at("polygon").size() >= 3);
    for (const auto& p : r["polygon"])
      REQUIRE(is_point(p));
    REQUIRE(r.at("area").is_number());
    REQUIRE(is_point(r.at("centroid")));
    REQUIRE(r.at("cell_count").is_number_integer());
    std::size_t cells = 0;
    for (const auto& run : r.at("cells")) {
      REQUIRE(run.size() == 3);
      REQUIRE(run[0] >= 0);
      REQUIRE(run[0] < g["height"]);
      REQUIRE(run[1].get<int>() + run[2].get<int>() <= g["width"].get<int>());
      cells += run[2].get<std::size_t>();
    }
    REQUIRE(cells == r["cell_count"]);
  }
  for (const auto& e : j.at("edges")) {
    REQUIRE(e.at("from") < n);
    REQUIRE(e.at("to") < n);
    REQUIRE(e.at("weight").is_number());
    REQUIRE(e.at("traversable").is_boolean());
    REQUIRE(!e.at("portals").empty());
    for (const auto& p : e["portals"]) {
      REQUIRE(is_point(p.at("a")));
      REQUIRE(is_point(p.at("b")));
      REQUIRE(p.at("width").is_number());
      REQUIRE(p.at("door").is_boolean());
      REQUIRE(p.at("traversable").is_boolean());
    }
  }
}

}  // namespace

TEST_CASE("topology exports read back", "[maps][topo][export]") {
  test::TempDir dir;
  test::write_two_rooms(dir.file("rooms.dxf"), {});
  const Environment env = Environment::build(dir.file("rooms.dxf"), {}, true);
  const auto files = write_map_outputs(env, dir.file("rooms"), {.grid = false});
  REQUIRE(files.size() == 3);

  const json j = json::parse(slurp(dir.file("rooms.topo.json")));
  check_schema(j);
  REQUIRE(j["regions"].size() == env.topology->regions().size());
  std::set<std::string> labels;
  for (const auto& r : j["regions"])
    labels.insert(r["label"]);
  CHECK(labels == std::set<std::string>{"Room A", "Room B"});
  REQUIRE(j["edges"].size() == 1);
  CHECK(j["edges"][0]["portals"][0]["width"].get<double>() == Approx(0.8).margin(0.005));
  CHECK(j["edges"][0]["portals"][0]["door"] == true);

  const std::string dot = slurp(dir.file("rooms.dot"));
  CHECK(dot.rfind("graph topology {", 0) == 0);
  CHECK(dot.find("r0 -- r1") != std::string::npos);
  CHECK(dot.find("Room A") != std::string::npos);

  const cv::Mat png = cv::imread(dir.file("rooms.topo.png").string(), cv::IMREAD_COLOR);
  REQUIRE(!png.empty());
  CHECK(png.cols % env.grid.width() == 0);  // scaled up by a whole factor
  CHECK(png.cols / env.grid.width() == png.rows / env.grid.height());
}

TEST_CASE("the shipped maps export a schema-valid topology", "[maps][topo][export]") {
  test::TempDir dir;
  MapsConfig config;
  config.grid.resolution = 0.05;
  config.topology.min_region_area = 2.0;
  for (const char* name : {"trinity", "office"}) {
    INFO(name);
    const auto dxf =
        std::filesystem::path(HYCAR_SOURCE_DIR) / "maps" / (std::string(name) + ".dxf");
    const Environment env = Environment::build(dxf, config, true);
    write_map_outputs(env, dir.file(name), {.grid = false});
    check_schema(json::parse(slurp(dir.file(std::string(name) + ".topo.json"))));
  }
}

namespace {

// The two rooms of write_two_rooms, with `label` for room A's text; its topology picture.
cv::Mat topo_png_labelled(const test::TempDir& dir, const std::string& name,
                          const std::string& label) {
  const auto dxf = dir.file(name + ".dxf");
  // write_two_rooms' walls and door, with only room A labelled.
  DxfWriter w(6);
  using V = DxfWriter::Vertex;
  auto rect = [&](double x0, double y0, double x1, double y1) {
    w.polyline("WALLS", {V{x0, y0}, V{x1, y0}, V{x1, y1}, V{x0, y1}}, true);
  };
  rect(0.0, 0.0, 4.3, 1.7);
  rect(0.1, 0.1, 4.2, 1.6);
  rect(2.1, 0.1, 2.2, 0.5);
  rect(2.1, 1.3, 2.2, 1.6);
  w.line("DOORS", 2.15, 0.5, 2.15, 1.3);
  w.text("LABELS", 0.4, 0.8, 0.1, label);
  w.save(dxf);
  const Environment env = Environment::build(dxf, {}, true);
  const auto& regions = env.topology->regions();
  CHECK(std::any_of(regions.begin(), regions.end(),
                    [&](const Region& r) { return r.label == label; }));
  const auto png = dir.file(name + ".topo.png");
  save_topo_png(*env.topology, env.grid, png);
  const cv::Mat img = cv::imread(png.string(), cv::IMREAD_COLOR);
  REQUIRE(!img.empty());
  return img;
}

bool same_image(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && cv::norm(a, b, cv::NORM_INF) == 0;
}

// HYCAR_LABEL_FONT set for one scope.
class LabelFont {
 public:
  explicit LabelFont(const std::string& path) { ::setenv("HYCAR_LABEL_FONT", path.c_str(), 1); }
  ~LabelFont() { ::unsetenv("HYCAR_LABEL_FONT"); }
};

}  // namespace

TEST_CASE("topology picture: a non-ASCII label is drawn as its letters, not as '?'",
          "[maps][topo][export]") {
  test::TempDir dir;
  const cv::Mat utf8 = topo_png_labelled(dir, "utf8", "Fællesrum");
  // What Hershey fonts drew for it: a '?' for each byte of the æ.
  const cv::Mat question = topo_png_labelled(dir, "question", "F??llesrum");
  const cv::Mat ascii = topo_png_labelled(dir, "ascii", "Fallesrum");
  CHECK_FALSE(same_image(utf8, question));
  CHECK_FALSE(same_image(utf8, ascii));
  // And the same picture every time.
  CHECK(same_image(utf8, topo_png_labelled(dir, "again", "Fællesrum")));
}

TEST_CASE("topology picture: a missing label font is one clear error, and no picture",
          "[maps][topo][export]") {
  test::TempDir dir;
  test::write_two_rooms(dir.file("rooms.dxf"), {});
  const Environment env = Environment::build(dir.file("rooms.dxf"), {}, true);
  const LabelFont missing(dir.file("no-such-font.ttf").string());
  try {
    write_map_outputs(env, dir.file("out") / "rooms", {});
    FAIL("the picture was drawn without its font");
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    CHECK(what.find('\n') == std::string::npos);
    CHECK(what.find("no-such-font.ttf") != std::string::npos);
    CHECK(what.find("fonts-dejavu-core") != std::string::npos);
  }
  // The outputs are a set: none of the others is left either.
  CHECK_FALSE(std::filesystem::exists(dir.file("out")));
}
