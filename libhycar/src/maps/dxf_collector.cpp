#include "dxf_collector.h"

#include <type_traits>

namespace hycar::maps::dxf {

void count_layers(const Collector& c, const std::vector<RawEntity>& entities,
                  const std::string& parent_layer, int depth, int max_depth,
                  std::map<std::string, LayerContent>& out) {
  for (const RawEntity& e : entities) {
    const std::string& layer = effective_layer(e, parent_layer);
    if (const auto* ins = std::get_if<RawInsert>(&e.geometry)) {
      const auto it = c.blocks.find(ins->block);
      if (it != c.blocks.end() && depth < max_depth) {
        for (int i = 0; i < ins->rows * ins->cols; ++i)
          count_layers(c, it->second.entities, layer, depth + 1, max_depth, out);
      }
      continue;
    }
    const char* type = std::visit(
        [](const auto& g) -> const char* {
          using G = std::decay_t<decltype(g)>;
          if constexpr (std::is_same_v<G, RawLine>)
            return "LINE";
          else if constexpr (std::is_same_v<G, RawPolyline>)
            return "POLYLINE";
          else if constexpr (std::is_same_v<G, RawArc>)
            return "ARC";
          else if constexpr (std::is_same_v<G, RawCircle>)
            return "CIRCLE";
          else if constexpr (std::is_same_v<G, RawText>)
            return g.multiline ? "MTEXT" : "TEXT";
          else if constexpr (std::is_same_v<G, RawHatch>)
            return "HATCH";
          else if constexpr (std::is_same_v<G, RawSpline>)
            return "SPLINE";
          else if constexpr (std::is_same_v<G, RawOther>)
            return g.type;
          else
            return "INSERT";
        },
        e.geometry);
    ++out[layer].by_type[type];
  }
}

}  // namespace hycar::maps::dxf
