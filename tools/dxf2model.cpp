// hycar-dxf2model: a DXF blueprint to a 3-D world model (.3ds, .obj, .dae, .stl, .ply), its
// walls extruded from the free space's boundary, for SimRob3D and any 3-D viewer.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "hycar/core/atomic_file.h"
#include "hycar/core/input_error.h"
#include "hycar/maps/dxf_drawing.h"
#include "hycar/maps/polygon_map.h"
#include "map_cli.h"
#include "simrob3d/extrude_map.h"

int main(int argc, char** argv) {
  CLI::App app{
      "Extrude a DXF blueprint into a 3-D model: a floor at z = 0 and walls along every edge of "
      "the free space, in metres, Z up. The format follows OUT's extension: .3ds, .obj, .dae, "
      ".stl or .ply.",
      "hycar-dxf2model"};
  std::string dxf, out;
  // The Trinity arena's walls are 27-34 cm high.
  double height = 0.30;
  hycar::cli::MapOptions options;
  app.add_option("dxf", dxf, "DXF blueprint")->required();
  app.add_option("-o,--output", out, "model file: .3ds, .obj, .dae, .stl or .ply")->required();
  app.add_option("--height", height, "wall height in m (default 0.30)")
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            try {
              if (std::stod(text) > 0)
                return {};
            } catch (const std::exception&) {
              return "'" + text + "' is not a number";
            }
            return "must be > 0 m, got " + text;
          },
          "M>0"));
  app.add_option("--config", options.config, "INI file with a [dxf] section");
  return hycar::cli::run(argc, argv, app, [&] {
    const hycar::maps::MapsConfig config = hycar::cli::load_maps_config(options);
    // Before reading the blueprint, so a wrong extension costs nothing.
    simrob3d::check_model_extension(out);

    const auto drawing = hycar::maps::read_dxf(dxf, config.dxf);
    hycar::maps::PolygonMap map;
    simrob3d::ExtrudedModel model;
    try {
      map = hycar::maps::PolygonMap::from_drawing(drawing, config.dxf);
      model = simrob3d::extrude_map(map, height);
    } catch (const hycar::InputError& e) {
      // The free-space step does not know which file it was given.
      if (!e.where().file.empty())
        throw;
      hycar::InputLocation where = e.where();
      where.file = dxf;
      throw hycar::InputError(where, e.problem());
    }
    // A missing directory is made once the model exists, as the other map tools make theirs.
    if (const auto parent = std::filesystem::path(out).parent_path(); !parent.empty())
      hycar::ensure_writable_directory(parent);
    simrob3d::write_model(model, out);

    for (const auto& w : drawing.warnings)
      std::cerr << "warning: " << dxf << ": " << w << "\n";
    const auto lo = map.min_corner(), hi = map.max_corner();
    std::printf("%s: extent %.2f x %.2f m, walls %.2f m high, %zu triangles; wrote %s\n",
                dxf.c_str(), hi.x - lo.x, hi.y - lo.y, height, model.triangle_count(), out.c_str());
    return 0;
  });
}
