// Speed of 3-D sensing. Target (issue 27): the paper's robot with 16 sonars in 3-D on the test
// arena (maps/arena3d.obj) runs at least 5 000 cycles per second headless; the same robot on the
// arena's blueprint (2-D: walls of full height) is timed in the same run, and so is the ray
// caster against MRPT's own scene ray tracing over the same triangles.
#include <catch2/catch.hpp>

#include <mrpt/opengl/CSetOfTriangles.h>
#include <mrpt/poses/CPose3D.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

#include "simrob3d/model_import.h"
#include "simrob3d/scenario.h"
#include "simrob3d/simulation.h"
#include "simrob3d/triangle_bvh.h"

namespace fs = std::filesystem;

namespace {

constexpr int kArenaCycles = 20000;

fs::path arena_scenario(bool model) {
  const fs::path dir = fs::temp_directory_path() / "hycar-bench";
  fs::create_directories(dir);
  const fs::path path = dir / (model ? "arena3d.ini" : "arena2d.ini");
  std::ofstream out(path);
  out << "@include " HYCAR_SOURCE_DIR "/config/3d/arena-common.ini\n"
      << "[world]\nmap = " HYCAR_SOURCE_DIR "/maps/arena3d.dxf\nmodel = "
      << (model ? HYCAR_SOURCE_DIR "/maps/arena3d.obj" : "") << "\n[run]\ncycles = " << kArenaCycles
      << "\n[controller]\ntype = trajectory\nspeed = 0.1\n"
         "waypoints = 0.40 0.50, 1.20 0.50, 1.20 1.00, 0.40 1.00\n";
  return path;
}

void time_arena(const char* what, bool model) {
  const auto scenario = simrob3d::Scenario::load(arena_scenario(model));
  const fs::path out = fs::temp_directory_path() / "hycar-bench" / "arena-run";
  const auto start = std::chrono::steady_clock::now();
  simrob3d::Simulation::run(scenario, 1, out);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%s: %d cycles in %.3f s = %.0f cycles/s (whole run, one core)\n", what, kArenaCycles,
              s, kArenaCycles / s);
  BENCHMARK(what) {
    return simrob3d::Simulation::run(scenario, 1, out).size();
  };
}

}  // namespace

TEST_CASE("3-D sensing: cycles per second of 16 sonars at two heights, model against blueprint",
          "[bench][sensing3d]") {
  time_arena("arena blueprint (2-D), 20000 cycles", false);
  time_arena("arena model (3-D), 20000 cycles", true);
}

TEST_CASE("3-D sensing: the BVH's rays against every triangle, and MRPT's scene ray tracing",
          "[bench][sensing3d]") {
  simrob3d::ModelImportOptions options;
  const auto mesh = simrob3d::import_model(HYCAR_SOURCE_DIR "/maps/arena3d.obj", options);
  // MRPT 2.5's CSetOfTriangles::traceRay fits a plane to each triangle through
  // getRegressionPlane, which throws "points are aligned" on every triangle of its own: it
  // cannot serve as the ray caster. Counted here, so that a later MRPT that can is noticed.
  std::size_t mrpt_takes = 0;
  for (const auto& t : mesh.triangles) {
    mrpt::opengl::TTriangle tri;
    for (int i = 0; i < 3; ++i)
      tri.vertex(i) = {static_cast<float>(t.p[i].x), static_cast<float>(t.p[i].y),
                       static_cast<float>(t.p[i].z)};
    auto alone = mrpt::opengl::CSetOfTriangles::Create();
    alone->insertTriangle(tri);
    try {
      double d = 0;
      alone->traceRay(mrpt::poses::CPose3D(), d);
      ++mrpt_takes;
    } catch (const std::exception&) {
    }
  }
  std::printf("MRPT's traceRay takes %zu of the arena's %zu triangles\n", mrpt_takes,
              mesh.triangles.size());
  const simrob3d::TriangleBvh bvh(mesh.triangles);
  // Rays from inside the arena, 9 cm up, in random directions up to 20 degrees off level.
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> x(0.1, 2.9), y(0.1, 1.9), yaw(-M_PI, M_PI),
      pitch(-0.35, 0.35);
  std::vector<std::pair<mrpt::math::TPoint3D, mrpt::math::TPoint3D>> rays(2000);
  for (auto& [from, dir] : rays) {
    const double a = yaw(rng), e = pitch(rng);
    from = {x(rng), y(rng), 0.09};
    dir = {std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e)};
  }
  // The anchor: each ray against every triangle, a BVH of one leaf.
  const simrob3d::TriangleBvh flat(mesh.triangles, mesh.triangles.size());
  for (const auto& [from, dir] : rays)
    REQUIRE(bvh.ray(from, dir, 10.0) == flat.ray(from, dir, 10.0));
  BENCHMARK("BVH, 2000 rays") {
    double sum = 0;
    for (const auto& [from, dir] : rays)
      sum += bvh.ray(from, dir, 10.0);
    return sum;
  };
  BENCHMARK("every triangle, 2000 rays") {
    double sum = 0;
    for (const auto& [from, dir] : rays)
      sum += flat.ray(from, dir, 10.0);
    return sum;
  };
}
