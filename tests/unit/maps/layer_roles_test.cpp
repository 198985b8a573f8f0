#include <catch2/catch.hpp>

#include <algorithm>

#include "hycar/maps/dxf_options.h"
#include "hycar/maps/layer_roles.h"

using namespace hycar::maps;

namespace {

LayerContent lines(int n) {
  return {{{"LINE", n}}};
}
LayerContent texts(int n) {
  return {{{"TEXT", n}}};
}

const LayerRole& role_of(const std::vector<LayerRole>& roles, const std::string& layer) {
  for (const LayerRole& r : roles) {
    if (r.layer == layer)
      return r;
  }
  FAIL("no layer " << layer);
  return roles.front();
}

}  // namespace

TEST_CASE("layer names in several languages give roles", "[maps][dxf][roles]") {
  struct Case {
    const char* layer;
    GeometryRole geometry;
    bool labels;
  };
  const Case cases[] = {
      {"Wand", GeometryRole::Wall, false},
      {"W\xC3\x84NDE", GeometryRole::Wall, false},  // WÄNDE: Latin-1 capitals fold too
      {"MUR_PORTEUR", GeometryRole::Wall, false},
      {"muros", GeometryRole::Wall, false},
      {"Pared", GeometryRole::Wall, false},
      {"\xE5\xA3\x81", GeometryRole::Wall, false},              // 壁
      {"\xE5\xA3\x81\xE7\xB7\x9A", GeometryRole::Wall, false},  // 壁線
      {"EXT-WALL", GeometryRole::Wall, false},
      {"2X6", GeometryRole::Wall, false},
      {"2x10 framing", GeometryRole::Wall, false},
      {"JAMB", GeometryRole::Wall, false},
      {"Fenster", GeometryRole::Wall, false},
      {"T\xC3\xBCr", GeometryRole::Door, false},    // Tür
      {"T\xC3\x9CREN", GeometryRole::Door, false},  // TÜREN
      {"tuer", GeometryRole::Door, false},
      {"portes", GeometryRole::Door, false},
      {"Puerta", GeometryRole::Door, false},
      {"\xE3\x83\x89\xE3\x82\xA2", GeometryRole::Door, false},  // ドア
      // Furniture moves, and is left out; the building's equipment stays.
      {"M\xC3\xB6"
       "bel",
       GeometryRole::Ignore, false},  // Möbel
      {"mobilier", GeometryRole::Ignore, false},
      {"Muebles", GeometryRole::Ignore, false},
      {"Furniture 3", GeometryRole::Ignore, false},
      {"EQUIPMENT", GeometryRole::Obstacle, false},
      {"ELEC-PLAN", GeometryRole::Ignore, false},
      {"PLUMBING", GeometryRole::Ignore, false},
      {"Bema\xC3\x9Fung", GeometryRole::Ignore, false},  // Bemaßung
      {"Wand-Schraffur", GeometryRole::Ignore, false},
      {"Beschriftung", GeometryRole::Unassigned, true},
      {"ROOMS", GeometryRole::Region, true},
  };
  for (const Case& c : cases) {
    INFO(c.layer);
    const auto roles = infer_layer_roles({{c.layer, lines(3)}, {"WALLS", lines(4)}}, DxfOptions{});
    const LayerRole& r = role_of(roles, c.layer);
    CHECK(r.source == RoleSource::Name);
    CHECK(r.geometry == c.geometry);
    CHECK(r.labels == c.labels);
  }
}

TEST_CASE("explicit patterns win over names, and patterns mode infers nothing",
          "[maps][dxf][roles]") {
  DxfOptions o;
  o.wall_layers = {"ELEC*"};
  const auto roles = infer_layer_roles({{"ELEC-PLAN", lines(2)}, {"Wand", lines(2)}}, o);
  CHECK(role_of(roles, "ELEC-PLAN").geometry == GeometryRole::Wall);
  CHECK(role_of(roles, "ELEC-PLAN").source == RoleSource::Pattern);
  CHECK(role_of(roles, "ELEC-PLAN").why == "pattern ELEC*");
  CHECK(role_of(roles, "Wand").source == RoleSource::Name);

  o.layer_roles = LayerRoleMode::Patterns;
  const auto fixed = infer_layer_roles({{"ELEC-PLAN", lines(2)}, {"Wand", lines(2)}}, o);
  CHECK(role_of(fixed, "Wand").geometry == GeometryRole::Unassigned);
  CHECK(role_of(fixed, "Wand").source == RoleSource::None);
}

TEST_CASE("content decides unknown layers only for what no other layer provides",
          "[maps][dxf][roles]") {
  LayerContent mixed = lines(10);
  mixed.by_type["TEXT"] = 3;
  LayerContent fills{{{"3DFACE", 2}, {"SOLID", 1}, {"HATCH", 1}, {"POINT", 4}, {"DIMENSION", 1}}};
  const auto alone = infer_layer_roles({{"0", mixed}, {"POCHE", fills}}, DxfOptions{});
  CHECK(role_of(alone, "0").geometry == GeometryRole::Wall);
  CHECK(role_of(alone, "0").labels);
  CHECK(role_of(alone, "0").source == RoleSource::Content);
  CHECK(role_of(alone, "POCHE").geometry == GeometryRole::Ignore);

  // With walls and labels elsewhere, layer 0's lines and texts stay out.
  const auto crowded =
      infer_layer_roles({{"0", mixed}, {"WALLS", lines(4)}, {"LABELS", texts(2)}}, DxfOptions{});
  CHECK(role_of(crowded, "0").geometry == GeometryRole::Unassigned);
  CHECK_FALSE(role_of(crowded, "0").labels);
  CHECK(role_of(crowded, "0").source == RoleSource::None);

  // A wall pattern matching only a layer of texts provides no walls.
  const auto useless = infer_layer_roles({{"WALL-TAGS", texts(2)}, {"0", lines(4)}}, DxfOptions{});
  CHECK(role_of(useless, "0").geometry == GeometryRole::Wall);
}

TEST_CASE("inferred roles written as patterns read back the same roles", "[maps][dxf][roles]") {
  LayerContent mixed = lines(10);
  mixed.by_type["MTEXT"] = 1;
  const std::map<std::string, LayerContent> layers{{"0", mixed},
                                                   {"T\xC3\xBCr", lines(2)},
                                                   {"odd*name,with;marks", lines(1)},
                                                   {"ELEC", lines(1)},
                                                   {"DIMS", lines(1)}};
  const auto first = infer_layer_roles(layers, DxfOptions{});
  const DxfOptions effective = with_inferred_roles(DxfOptions{}, first);
  const auto has = [](const std::vector<std::string>& list, const std::string& item) {
    return std::find(list.begin(), list.end(), item) != list.end();
  };
  CHECK(has(effective.wall_layers, "0"));
  CHECK(has(effective.label_layers, "0"));
  CHECK(has(effective.door_layers, "T\xC3\xBCr"));
  CHECK(has(effective.wall_layers, "odd\\*name?with?marks"));
  const auto again = infer_layer_roles(layers, effective);
  REQUIRE(again.size() == first.size());
  for (std::size_t i = 0; i < first.size(); ++i) {
    INFO(first[i].layer);
    CHECK(again[i].source == RoleSource::Pattern);
    CHECK(again[i].geometry == first[i].geometry);
    CHECK(again[i].labels == first[i].labels);
  }
  // The escaped name matches itself and nothing else.
  CHECK(layer_matches("odd*name,with;marks", effective.ignore_layers) == false);
  CHECK(geometry_role_by_pattern("odd*name,with;marks", effective) == GeometryRole::Wall);
  CHECK(geometry_role_by_pattern("oddXname,with;marks", effective) == GeometryRole::Unassigned);
  CHECK(inferred_roles_summary(again).empty());
  CHECK_THAT(inferred_roles_summary(first), Catch::Matchers::Contains("0: walls+labels"));
}
