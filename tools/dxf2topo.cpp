// hycar-dxf2topo: a DXF blueprint to a topological map (JSON, Graphviz DOT, PNG).
#include "map_cli.h"

int main(int argc, char** argv) {
  return hycar::cli::run_map_tool(
      argc, argv, "hycar-dxf2topo",
      "Convert a DXF blueprint into a topological map of regions and portals: PREFIX.topo.json, "
      "PREFIX.dot, PREFIX.topo.png.",
      true);
}
