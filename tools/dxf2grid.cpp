// hycar-dxf2grid: a DXF blueprint to an occupancy grid (PNG, MRPT .gridmap.gz, ROS PGM + YAML).
#include "map_cli.h"

int main(int argc, char** argv) {
  return hycar::cli::run_map_tool(
      argc, argv, "hycar-dxf2grid",
      "Convert a DXF blueprint into an occupancy grid: PREFIX.png, PREFIX.gridmap.gz (MRPT), "
      "PREFIX.pgm + PREFIX.yaml (ROS map_server), and PREFIX.cspace.* for a robot radius > 0.",
      false);
}
