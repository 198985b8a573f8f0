#pragma once

#include <initializer_list>
#include <map>
#include <string>
#include <vector>

namespace hycar::maps {

struct DxfOptions;

// [dxf] layer_roles: whether layers the *_layers patterns leave out get a role of their own.
enum class LayerRoleMode { Auto, Patterns };
const std::vector<std::string>& layer_role_mode_choices();

// What geometry (everything but TEXT and MTEXT) on a layer becomes.
enum class GeometryRole { Ignore, Door, Obstacle, Region, Centerline, Wall, Unassigned };
const char* name_of(GeometryRole role);

// Where a layer's role came from.
enum class RoleSource { Pattern, Name, Content, None };

// What a layer holds once blocks are expanded (entities on layer 0 inside a block counted on
// the layer of the INSERT), by DXF entity type.
struct LayerContent {
  std::map<std::string, int> by_type;

  int linework() const;  // LINE, polylines, ARC, CIRCLE, SPLINE: what can be walls
  int texts() const;     // TEXT and MTEXT
  int total() const;
  int count_of(std::initializer_list<const char*> types) const;
};

// The role a layer got, and why: one line of `hycar maps` output, and the lists the effective
// config spells out.
struct LayerRole {
  std::string layer;
  LayerContent content;
  GeometryRole geometry = GeometryRole::Unassigned;
  bool labels = false;  // its TEXT/MTEXT name the rooms they stand in
  RoleSource source = RoleSource::None;
  std::string
      why{};  // "pattern WALL*", "name: wand", "content: 24 lines, no layer named for walls"

  // "Wand: walls (name: wand); 20 LINE, 4 ARC"
  std::string describe() const;
};

// True when one of the glob patterns (`*`, `?`, `[..]`) matches the layer name, regardless of
// case (ASCII).
bool layer_matches(const std::string& layer, const std::vector<std::string>& patterns);

// The role of geometry on a layer by the *_layers patterns alone: the first of ignore, door,
// obstacle, region, centre-line and wall that matches. label_layers only decide texts.
GeometryRole geometry_role_by_pattern(const std::string& layer, const DxfOptions& options);
// Texts are labels on layers label_layers match and ignore_layers do not.
bool labels_by_pattern(const std::string& layer, const DxfOptions& options);

// Every layer's role, in layer-name order. The patterns decide first; with layer_roles = auto, a
// layer no pattern names gets its role from its name (wall / Wand / mur / muro / pared / 壁,
// door / Tür / porte / puerta / ドア, lumber sizes such as 2X6; furniture / Möbel / mobilier /
// mueble, ELEC*, PLUMB*, ... ignored), and failing that from its content, but only for what no
// other layer provides: its lines are walls when no layer holds walls by pattern or name, its texts
// labels when none holds labels. Layer 0, where drawings without layers put everything, is no
// exception: it is a name like any other.
std::vector<LayerRole> infer_layer_roles(const std::map<std::string, LayerContent>& layers,
                                         const DxfOptions& options);

// The options with each layer whose role came from its name or content added, by its exact
// name, to the lists of its role: the effective [dxf] a user can copy and correct, and which
// reads the drawing as the inference did.
DxfOptions with_inferred_roles(DxfOptions options, const std::vector<LayerRole>& roles);

// "2 inferred (2X6: walls, ELEC-PLAN: ignored)", or "" when the patterns decided every layer.
std::string inferred_roles_summary(const std::vector<LayerRole>& roles);

}  // namespace hycar::maps
