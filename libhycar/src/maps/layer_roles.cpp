#include "hycar/maps/layer_roles.h"

#include <fnmatch.h>

#include <algorithm>
#include <cctype>
#include <regex>
#include <string_view>

#include "hycar/maps/dxf_options.h"

namespace hycar::maps {
namespace {

// Words layer names are made of, lower case, matched at the start of a name's words (so that
// "wall" names "A-WALL-EXT" and "Walls", "tür" names "Türen"). The first kind that matches wins,
// in this order: a hatch or dimension layer named after walls ("WALL-HATCH") is still hatching.
struct NameKind {
  GeometryRole geometry;
  bool labels;
  std::vector<std::string_view> words;
  std::string_view note = {};  // said after the matching word, when the role needs a reason
};

const std::vector<NameKind>& name_kinds() {
  static const std::vector<NameKind> kinds{
      {GeometryRole::Ignore,
       false,
       {"dim",       "bemaßung", "bemassung", "cote",  "cotation", "cota",  "hatch",
        "schraffur", "hachure",  "defpoints", "elec",  "electric", "power", "light",
        "lighting",  "plumb",    "sanit",     "hvac",  "mech",     "grid",  "axis",
        "achse",     "title",    "border",    "vport", "viewport", "xref",  "note"}},
      // Furniture moves: a map of it is wrong the day a desk is pushed aside, and a robot
      // senses what stands in its way. The building's fixtures (equipment) stay.
      {GeometryRole::Ignore,
       false,
       {"furn", "möbel", "moebel", "mobilier", "meuble", "mueble", "家具"},
       "; furniture moves: list the layer in [dxf] obstacle_layers to map it"},
      {GeometryRole::Door,
       false,
       {"door", "tür", "tuer", "porte", "puerta", "porta", "ドア", "扉"}},
      {GeometryRole::Obstacle, false, {"equip", "eqpm"}},
      // Room layers carry the room's outline and its name.
      {GeometryRole::Region, true, {"room", "raum", "räume", "pièce", "habitacion", "部屋"}},
      {GeometryRole::Unassigned,
       true,
       {"text", "label", "anno", "texte", "texto", "beschrift", "文字"}},
      // Windows close the wall they sit in for a robot; studs, jambs and lumber sizes (see
      // is_lumber) are what framing drawings draw walls with; a structure layer holds the
      // building's load-bearing walls and columns.
      {GeometryRole::Wall, false, {"wall",  "wand",    "wände",   "mauer",   "mur",       "muro",
                                   "pared", "parede",  "cloison", "tabique", "partition", "stud",
                                   "jamb",  "fenster", "window",  "fenêtre", "fenetre",   "ventana",
                                   "glaz",  "struct",  "壁",      "窓"}},
  };
  return kinds;
}

// ASCII and the Latin-1 capitals (UTF-8 C3 80..9E but for ×) in lower case, so that TÜR reads
// as tür. Other scripts have no case, or are left as they are.
std::string lower(const std::string& s) {
  std::string out = s;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const auto c = static_cast<unsigned char>(out[i]);
    if (c < 0x80) {
      out[i] = static_cast<char>(std::tolower(c));
    } else if (c == 0xC3 && i + 1 < out.size()) {
      const auto n = static_cast<unsigned char>(out[i + 1]);
      if (n >= 0x80 && n <= 0x9E && n != 0x97)
        out[i + 1] = static_cast<char>(n + 0x20);
      ++i;
    }
  }
  return out;
}

// Words split at ASCII punctuation and spaces; bytes of other scripts stay inside words.
std::vector<std::string> words_of(const std::string& lowered) {
  std::vector<std::string> words(1);
  for (char c : lowered) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x80 && !std::isalnum(u)) {
      if (!words.back().empty())
        words.emplace_back();
    } else {
      words.back() += c;
    }
  }
  if (words.back().empty())
    words.pop_back();
  return words;
}

// 2X4, 2x6, 2X10: lumber sizes, the layers framing plans draw their walls on.
bool is_lumber(const std::string& word) {
  static const std::regex lumber("[0-9]{1,2}x[0-9]{1,2}");
  return std::regex_match(word, lumber);
}

bool has_multibyte(std::string_view s) {
  return std::any_of(s.begin(), s.end(),
                     [](char c) { return static_cast<unsigned char>(c) >= 0x80; });
}

// Words in scripts without spaces (壁, ドア) are looked for anywhere in the name; the others at
// the start of a word.
bool names(const std::string& lowered, const std::vector<std::string>& words, std::string_view w) {
  const bool cjk = has_multibyte(w) && static_cast<unsigned char>(w.front()) >= 0xE0;
  if (cjk)
    return lowered.find(w) != std::string::npos;
  return std::any_of(words.begin(), words.end(),
                     [&](const std::string& word) { return word.rfind(w, 0) == 0; });
}

struct NameMatch {
  const NameKind* kind = nullptr;
  std::string word;
};

bool is_ignore(const NameKind& kind) {
  return kind.geometry == GeometryRole::Ignore;
}

// Hatching and annotation anywhere in a name make it no wall ("Wand-Schraffur"); otherwise the
// name's first word that means something decides, so that MUR_PORTEUR (bearing wall) is a wall
// and not a door for its "porte". Words in scripts without spaces are looked for last.
NameMatch role_by_name(const std::string& layer) {
  const std::string lowered = lower(layer);
  const std::vector<std::string> words = words_of(lowered);
  const auto kind_of = [&](const std::vector<std::string>& some, bool ignore) -> NameMatch {
    for (const NameKind& kind : name_kinds()) {
      if (is_ignore(kind) != ignore)
        continue;
      for (std::string_view w : kind.words) {
        if (names(lowered, some, w))
          return {&kind, std::string(w)};
      }
      for (const std::string& word : some) {
        if (kind.geometry == GeometryRole::Wall && is_lumber(word))
          return {&kind, word};
      }
    }
    return {};
  };
  if (NameMatch m = kind_of(words, true); m.kind)
    return m;
  for (const std::string& word : words) {
    if (NameMatch m = kind_of({word}, false); m.kind)
      return m;
  }
  return kind_of({}, false);
}

const std::string* matching_pattern(const std::string& layer,
                                    const std::vector<std::string>& patterns) {
  for (const auto& p : patterns) {
    if (fnmatch(p.c_str(), layer.c_str(), FNM_CASEFOLD) == 0)
      return &p;
  }
  return nullptr;
}

struct PatternList {
  GeometryRole role;
  std::vector<std::string> DxfOptions::*list;
};

// The geometry lists in the order they are tried.
const PatternList kGeometryLists[] = {
    {GeometryRole::Ignore, &DxfOptions::ignore_layers},
    {GeometryRole::Door, &DxfOptions::door_layers},
    {GeometryRole::Obstacle, &DxfOptions::obstacle_layers},
    {GeometryRole::Region, &DxfOptions::region_layers},
    {GeometryRole::Centerline, &DxfOptions::centerline_layers},
    {GeometryRole::Wall, &DxfOptions::wall_layers},
};

// Fills role and reason from the patterns; false when none names the layer.
bool by_pattern(LayerRole& r, const DxfOptions& o) {
  std::string why;
  for (const PatternList& l : kGeometryLists) {
    if (const std::string* p = matching_pattern(r.layer, o.*l.list)) {
      r.geometry = l.role;
      why = "pattern " + *p;
      break;
    }
  }
  if (r.geometry != GeometryRole::Ignore) {
    if (const std::string* p = matching_pattern(r.layer, o.label_layers)) {
      r.labels = true;
      why += (why.empty() ? "pattern " : ", label pattern ") + *p;
    }
  }
  if (why.empty())
    return false;
  r.source = RoleSource::Pattern;
  r.why = why;
  return true;
}

bool by_name(LayerRole& r) {
  const NameMatch m = role_by_name(r.layer);
  if (!m.kind)
    return false;
  r.geometry = m.kind->geometry;
  r.labels = m.kind->labels;
  r.source = RoleSource::Name;
  r.why = "name: " + m.word + std::string(m.kind->note);
  return true;
}

std::string counted(int n, const char* what) {
  return std::to_string(n) + " " + what;
}

// What is left to a layer no pattern or name decides: walls and labels if no other layer holds
// them, nothing for hatches, dimensions, points and faces.
void by_content(LayerRole& r, bool walls_known, bool labels_known) {
  std::string why;
  if (!walls_known && r.content.linework() > 0) {
    r.geometry = GeometryRole::Wall;
    why = counted(r.content.linework(), "lines") + " and no layer named for walls";
  }
  if (!labels_known && r.content.texts() > 0) {
    r.labels = true;
    why += (why.empty() ? "" : "; ") + counted(r.content.texts(), "texts") +
           " and no layer named for labels";
  }
  if (why.empty() && r.content.linework() == 0 && r.content.texts() == 0) {
    r.geometry = GeometryRole::Ignore;
    why = "nothing but hatches, dimensions, points, faces or blocks";
  }
  if (why.empty()) {
    r.why = "unknown name; walls and labels come from other layers";
    return;
  }
  r.source = RoleSource::Content;
  r.why = "content: " + why;
}

// A layer name as a pattern that matches only itself and survives the INI list syntax: glob
// characters escaped, and the characters a list or comment would cut (',', ';', '#', spaces at
// either end) replaced by '?'.
std::string as_pattern(const std::string& layer) {
  std::string p;
  for (std::size_t i = 0; i < layer.size(); ++i) {
    const char c = layer[i];
    const bool at_end = i == 0 || i + 1 == layer.size();
    if (c == '*' || c == '?' || c == '[' || c == '\\') {
      p += '\\';
      p += c;
    } else if (c == ',' || c == ';' || c == '#' || (at_end && (c == ' ' || c == '\t'))) {
      p += '?';
    } else {
      p += c;
    }
  }
  return p;
}

}  // namespace

const std::vector<std::string>& layer_role_mode_choices() {
  static const std::vector<std::string> choices{"auto", "patterns"};
  return choices;
}

const char* name_of(GeometryRole role) {
  switch (role) {
    case GeometryRole::Ignore:
      return "ignored";
    case GeometryRole::Door:
      return "doors";
    case GeometryRole::Obstacle:
      return "obstacles";
    case GeometryRole::Region:
      return "room outlines";
    case GeometryRole::Centerline:
      return "centre-line walls";
    case GeometryRole::Wall:
      return "walls";
    case GeometryRole::Unassigned:
      break;
  }
  return "unused";
}

int LayerContent::linework() const {
  return count_of({"LINE", "POLYLINE", "ARC", "CIRCLE", "SPLINE"});
}

int LayerContent::texts() const {
  return count_of({"TEXT", "MTEXT"});
}

int LayerContent::count_of(std::initializer_list<const char*> types) const {
  int n = 0;
  for (const char* type : types) {
    const auto it = by_type.find(type);
    n += it == by_type.end() ? 0 : it->second;
  }
  return n;
}

int LayerContent::total() const {
  int n = 0;
  for (const auto& [type, count] : by_type)
    n += count;
  return n;
}

std::string LayerRole::describe() const {
  std::string role = name_of(geometry);
  if (labels)
    role = geometry == GeometryRole::Unassigned ? "labels" : role + " and labels";
  std::string types;
  for (const auto& [type, n] : content.by_type)
    types += (types.empty() ? "" : ", ") + std::to_string(n) + " " + type;
  return layer + ": " + role + " (" + why + "); " + (types.empty() ? "empty" : types);
}

bool layer_matches(const std::string& layer, const std::vector<std::string>& patterns) {
  return matching_pattern(layer, patterns) != nullptr;
}

GeometryRole geometry_role_by_pattern(const std::string& layer, const DxfOptions& options) {
  for (const PatternList& l : kGeometryLists) {
    if (layer_matches(layer, options.*l.list))
      return l.role;
  }
  return GeometryRole::Unassigned;
}

bool labels_by_pattern(const std::string& layer, const DxfOptions& options) {
  return !layer_matches(layer, options.ignore_layers) && layer_matches(layer, options.label_layers);
}

std::vector<LayerRole> infer_layer_roles(const std::map<std::string, LayerContent>& layers,
                                         const DxfOptions& options) {
  std::vector<LayerRole> roles;
  for (const auto& [name, content] : layers)
    roles.push_back({.layer = name, .content = content});
  const bool infer = options.layer_roles == LayerRoleMode::Auto;
  for (LayerRole& r : roles) {
    if (!by_pattern(r, options) && !(infer && by_name(r)))
      r.why = infer ? "" : "in no [dxf] *_layers list";
  }
  if (!infer)
    return roles;
  const auto holds = [&](auto&& pred) { return std::any_of(roles.begin(), roles.end(), pred); };
  const bool walls_known = holds([](const LayerRole& r) {
    return (r.geometry == GeometryRole::Wall || r.geometry == GeometryRole::Centerline) &&
           r.content.linework() > 0;
  });
  const bool labels_known =
      holds([](const LayerRole& r) { return r.labels && r.content.texts() > 0; });
  for (LayerRole& r : roles) {
    if (r.source == RoleSource::None)
      by_content(r, walls_known, labels_known);
  }
  return roles;
}

DxfOptions with_inferred_roles(DxfOptions options, const std::vector<LayerRole>& roles) {
  for (const LayerRole& r : roles) {
    if (r.source != RoleSource::Name && r.source != RoleSource::Content)
      continue;
    const std::string pattern = as_pattern(r.layer);
    for (const PatternList& l : kGeometryLists) {
      if (l.role == r.geometry)
        (options.*l.list).push_back(pattern);
    }
    if (r.labels)
      options.label_layers.push_back(pattern);
  }
  return options;
}

std::string inferred_roles_summary(const std::vector<LayerRole>& roles) {
  std::string list;
  int n = 0;
  for (const LayerRole& r : roles) {
    if (r.source != RoleSource::Name && r.source != RoleSource::Content)
      continue;
    ++n;
    std::string role = name_of(r.geometry);
    if (r.labels)
      role = r.geometry == GeometryRole::Unassigned ? "labels" : role + "+labels";
    list += (list.empty() ? "" : ", ") + r.layer + ": " + role;
  }
  return n == 0 ? std::string{} : std::to_string(n) + " layer roles inferred (" + list + ")";
}

}  // namespace hycar::maps
