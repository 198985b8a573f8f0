// fuzz_seeds DIR: writes the seed files tests/data has no copy of, with the rawlog tests' own
// synthetic run (a laser robot in a small room): both rawlog formats, a .gridmap and a
// .simplemap. They are short, because the fuzzer mutates every byte of its seeds: five steps,
// and a grid at 0.2 m. The MRPT files come gzip-compressed; tools/fuzz.sh unpacks them, since a
// mutated gzip stream mostly fails its checksum before MRPT sees a byte.
#include <cstdio>
#include <filesystem>

#include "localizer/rawlog_synthetic.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_seeds DIR\n");
    return 2;
  }
  namespace test = hycar::test;
  const std::filesystem::path dir = argv[1];
  std::filesystem::create_directories(dir);
  const auto room = test::synthetic_room_polygons();
  auto path = test::synthetic_path();
  path.resize(5);
  test::write_actions_rawlog(dir / "actions.rawlog", room, path, false);
  test::write_observations_rawlog(dir / "observations.rawlog.gz", room, path);
  test::write_simplemap(dir / "room.simplemap.gz", room, path);
  hycar::maps::GridOptions coarse;
  coarse.resolution = 0.2;
  test::write_gridmap(dir / "room.gridmap.gz", hycar::maps::GridMap::rasterize(room, coarse));
  return 0;
}
