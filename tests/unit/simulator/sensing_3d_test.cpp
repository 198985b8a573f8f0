// Sensing in a 3-D model world, against geometry worked out by hand: a sonar's cone opens up and
// down, so a table top above it is seen only where the cone has reached its height, its legs at
// any range, and an overhang it passes under is still met by the robot's body.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "hycar/experiment/experiment_scenario.h"
#include "hycar/experiment/scenario_run.h"
#include "simrob3d/model_import.h"
#include "simrob3d/simulation.h"
#include "simrob3d/triangle_bvh.h"
#include "simrob3d/world.h"
#include "support/read_file.h"
#include "support/temp_dir.h"

namespace {

using simrob3d::ModelMesh;
using simrob3d::ModelTriangle;

constexpr double kConeDegree = std::numbers::pi / 180;

// A closed axis-aligned box, its faces as twelve triangles facing out.
void add_mesh_box(ModelMesh& mesh, double x0, double y0, double z0, double x1, double y1,
                  double z1) {
  const simrob3d::ModelPoint c[8] = {{x0, y0, z0}, {x1, y0, z0}, {x1, y1, z0}, {x0, y1, z0},
                                     {x0, y0, z1}, {x1, y0, z1}, {x1, y1, z1}, {x0, y1, z1}};
  static const int kFaces[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7},
                                    {0, 1, 5}, {0, 5, 4}, {1, 2, 6}, {1, 6, 5},
                                    {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  for (const auto& f : kFaces)
    mesh.triangles.push_back(ModelTriangle{{c[f[0]], c[f[1]], c[f[2]]}});
}

// A world that senses `mesh` (floor at 0) from a sensor `height` above the floor.
struct SensedWorld {
  simrob3d::World world;
  SensedWorld(const ModelMesh& mesh, double height) {
    world.add_sensing_plane(height, simrob3d::slice_mesh(mesh, height));
    world.set_surface(std::make_shared<const simrob3d::TriangleBvh>(mesh.triangles), 0.0);
  }
  // A sonar at the origin looking along +x: 30 degrees across, `vertical` degrees high.
  double sonar(double height, double vertical_deg, double max_range = 3.0) const {
    return world.nearest_in_3d_cone({0, 0}, height, 0.0, 30 * kConeDegree,
                                    vertical_deg * kConeDegree, max_range);
  }
};

}  // namespace

TEST_CASE("3-D sonar: a table top is first seen where the cone's upper edge reaches it",
          "[simulator][sensing3d]") {
  // The top spans x 1..3 at 0.70..0.74 m; its legs stand at the corners, 44 degrees off the
  // axis at the nearest, outside the cone. A sonar 0.20 m high, 30 degrees high, reaches 0.70 m
  // at 0.50 / tan 15° = 1.87 m out, under the top: the echo comes from 0.50 / sin 15° away.
  ModelMesh mesh;
  add_mesh_box(mesh, 1.0, -1.0, 0.70, 3.0, 1.0, 0.74);
  for (const double x : {1.0, 2.96})
    for (const double y : {-1.0, 0.96})
      add_mesh_box(mesh, x, y, 0.0, x + 0.04, y + 0.04, 0.70);
  const SensedWorld w(mesh, 0.20);
  CHECK(w.sonar(0.20, 30) == Approx(0.50 / std::sin(15 * kConeDegree)).epsilon(1e-9));
  // Flat in its plane, the same sonar sees nothing of the table within range.
  CHECK(w.sonar(0.20, 0) == 3.0);
  // A narrower cone reaches the top farther out, beyond the range: no echo.
  CHECK(w.sonar(0.20, 10, 2.5) == 2.5);
}

TEST_CASE("3-D sonar: a table top whose edge lies inside the cone echoes from its edge",
          "[simulator][sensing3d]") {
  // The top starts at x = 2.5, beyond where the cone's edge reaches 0.70 m: the nearest point
  // in the cone is the middle of its front's lower edge, (2.5, 0, 0.70), 11.3 degrees up.
  ModelMesh mesh;
  add_mesh_box(mesh, 2.5, -1.0, 0.70, 4.0, 1.0, 0.74);
  const SensedWorld w(mesh, 0.20);
  CHECK(w.sonar(0.20, 30) == Approx(std::hypot(2.5, 0.5)).epsilon(1e-9));
}

TEST_CASE("3-D sonar: a table's leg is seen at any range, from any mount height",
          "[simulator][sensing3d]") {
  ModelMesh mesh;
  add_mesh_box(mesh, 2.0, -0.02, 0.0, 2.04, 0.02, 0.70);
  for (const double height : {0.05, 0.20, 0.60}) {
    const SensedWorld w(mesh, height);
    INFO("mount height " << height);
    CHECK(w.sonar(height, 30) == Approx(2.0).epsilon(1e-12));
    CHECK(w.sonar(height, 0) == Approx(2.0).epsilon(1e-12));
  }
}

TEST_CASE("3-D sonar: the floor returns no echo, what stands on it does",
          "[simulator][sensing3d]") {
  // A floor quad at 0 and a step 3 cm high at x 0.5..1.0: a sonar 5 cm high, looking 20 degrees
  // up and down, would meet the floor at 0.05 / tan 10° = 0.28 m, and meets the step's front.
  ModelMesh mesh;
  mesh.triangles.push_back({{{-5, -5, 0}, {5, -5, 0}, {5, 5, 0}}});
  mesh.triangles.push_back({{{-5, -5, 0}, {5, 5, 0}, {-5, 5, 0}}});
  add_mesh_box(mesh, 0.5, -1.0, 0.0, 1.0, 1.0, 0.03);
  // The world builder leaves the floor out of the surface; here, by hand, the same.
  ModelMesh surface = mesh;
  surface.triangles.erase(surface.triangles.begin(), surface.triangles.begin() + 2);
  const SensedWorld w(surface, 0.05);
  // The step's front is 0.5 m out and 2 cm below the sonar: its nearest point in the cone.
  CHECK(w.sonar(0.05, 20) == Approx(std::hypot(0.5, 0.02)).epsilon(1e-9));
  // Its plane at 5 cm crosses nothing of the step.
  CHECK(w.sonar(0.05, 0) == 3.0);
}

namespace {

// A run in maps/arena3d.obj of the paper's robot `height` tall with one sonar 2 cm high,
// `vertical_deg` high, facing the shelf from (2.30, 0.40) and driven towards the wall behind it.
struct ShelfRun {
  simrob3d::Simulation::Metrics metrics;
  double first_reading = 0, last_y = 0;
};

ShelfRun shelf_run(double height, double vertical_deg) {
  const hycar::test::TempDir dir;
  const auto ini = dir.file("shelf.ini");
  const std::filesystem::path source = HYCAR_SOURCE_DIR;
  std::ofstream(ini) << "@include " << (source / "config/defaults/paper-robot.ini").string()
                     << "\n[world]\nmap = " << (source / "maps/arena3d.dxf").string()
                     << "\nmodel = " << (source / "maps/arena3d.obj").string()
                     << "\n[robot]\nheight = " << height
                     << "\nground_clearance = 0.02\nstart_x = 2.30\n"
                        "start_y = 0.40\nstart_theta_deg = -90\n"
                        "[sonar]\nvertical_aperture_deg = "
                     << vertical_deg
                     << "\nposes = 0.04 0 0 0.02\n"
                        "[controller]\ntype = trajectory\nspeed = 0.05\n"
                        "waypoints = 2.30 0.40, 2.30 0.05\n[run]\ncycles = 80\n";
  const auto sc = hycar::experiment::ExperimentScenario::load(ini.string());
  ShelfRun run{.metrics = hycar::experiment::run_scenario(sc, 1, dir.file("run"))};
  const std::string cycles = hycar::test::read_file(dir.file("run/cycles.csv"));
  const auto row = cycles.find('\n') + 1;
  const std::string first = cycles.substr(row, cycles.find('\n', row) - row);
  run.first_reading = std::stod(first.substr(first.rfind(',') + 1));
  const std::string last = cycles.substr(cycles.rfind('\n', cycles.size() - 2) + 1);
  // cycle, time, true_x, true_y, ...
  std::size_t at = 0;
  for (int comma = 0; comma < 3; ++comma)
    at = last.find(',', at) + 1;
  run.last_y = std::stod(last.substr(at));
  return run;
}

}  // namespace

TEST_CASE("3-D arena: the body meets an overhang that a low sonar passes under",
          "[simulator][sensing3d]") {
  // maps/arena3d.obj: a shelf from 6 to 12 cm above the floor, 15 cm out from the south wall
  // (y 0.02 to 0.17), from x 2.0 to 2.6. A sonar 2 cm high whose cone is 6 degrees high rises
  // 3 degrees, still under the shelf's 6 cm when it reaches the wall behind: from y = 0.36 it
  // sees the wall's face at 0.02, 0.34 away, not the shelf's front, 0.19 away; a cone 30
  // degrees high reaches the shelf.
  const ShelfRun narrow = shelf_run(0.10, 6);
  CHECK(narrow.first_reading == Approx(0.34).margin(0.04));
  CHECK(shelf_run(0.10, 30).first_reading == Approx(0.19).margin(0.03));
  // A body 10 cm tall meets the shelf: it stops with its centre half a length (4 cm) behind the
  // shelf's front. One 5 cm tall drives under it, on towards the wall.
  CHECK(narrow.metrics.at("collisions") >= 1);
  CHECK(narrow.last_y == Approx(0.17 + 0.04).margin(0.01));
  const ShelfRun low = shelf_run(0.05, 6);
  CHECK(low.metrics.at("collisions") == 0);
  CHECK(low.last_y < 0.12);
}
