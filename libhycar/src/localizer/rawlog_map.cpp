#include "hycar/localizer/rawlog_map.h"

#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/io/CMemoryStream.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/maps/CSimpleMap.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationRange.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/poses/CPose3D.h>
#include <mrpt/poses/CPose3DPDF.h>
#include <mrpt/serialization/CArchive.h>
#include <mrpt/serialization/archiveFrom_std_vector.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "hycar/core/bounded_read.h"
#include "hycar/core/input_error.h"
#include "hycar/maps/environment.h"

namespace hycar::localizer {
namespace {

namespace fs = std::filesystem;

// What MRPT reports is a multi-line dump; its first line names the failure.
std::string first_line(const std::exception& e) {
  std::string s = e.what();
  const auto end = s.find('\n');
  return end == std::string::npos ? s : s.substr(0, end);
}

std::string lower_extension(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

std::string format_of(const fs::path& file) {
  const std::string ext = lower_extension(file);
  if (ext == ".dxf" || ext == ".gridmap" || ext == ".simplemap")
    return ext.substr(1);
  if (ext == ".gz") {
    const std::string inner = lower_extension(file.stem());
    if (inner == ".gridmap" || inner == ".simplemap")
      return inner.substr(1);
  }
  throw InputError({.file = file.string()},
                   "unknown map format; expected .dxf, .gridmap[.gz] or .simplemap[.gz]");
}

// Reads one MRPT object of type T from a gzip-compressed or plain file.
template <class T>
void read_mrpt(const fs::path& file, const std::string& what, T& object) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec))
    throw InputError({.file = file.string()}, "no such file");
  mrpt::io::CFileGZInputStream stream;
  if (!stream.open(file.string()))
    throw InputError({.file = file.string()}, "cannot be opened for reading");
  try {
    mrpt::serialization::archiveFrom(stream) >> object;
  } catch (const std::exception& e) {
    throw InputError({.file = file.string()},
                     "not " + what + ", or cut short (MRPT: " + first_line(e) + ")");
  }
}

// How far from its sensor an observation reaches into the grid: MRPT grows the grid to each
// range a scan or a sonar reports, however large, and not only up to the insertion distance.
double reach_of(const mrpt::obs::CObservation& observation, double insert_distance) {
  double reach = insert_distance;
  if (const auto* scan = dynamic_cast<const mrpt::obs::CObservation2DRangeScan*>(&observation)) {
    reach = std::max(reach, static_cast<double>(scan->maxRange));
    for (std::size_t k = 0; k < scan->getScanSize(); ++k)
      reach = std::max(reach, static_cast<double>(std::fabs(scan->getScanRange(k))));
  } else if (const auto* sonar = dynamic_cast<const mrpt::obs::CObservationRange*>(&observation)) {
    reach = std::max(reach, static_cast<double>(sonar->maxSensorDistance));
    for (const auto& m : sonar->sensedData) {
      reach = std::max(reach, static_cast<double>(std::fabs(m.sensedDistance)));
      reach = std::max(reach, std::hypot(m.sensorPose.x, m.sensorPose.y));
    }
  }
  return reach;
}

// The grid MRPT grows has no bound of its own: a pose or a range far out (one mutated float)
// overflows its cell count, and it writes past the grid. So the extent the observations reach is
// bounded first, at the cost of one pass over them: its grid must fit the cap.
void check_simplemap_extent(const fs::path& file, const mrpt::maps::CSimpleMap& simplemap,
                            const maps::GridOptions& grid, double insert_distance) {
  double min_x = -10, max_x = 10, min_y = -10, max_y = 10;  // the initial extent, below
  for (std::size_t i = 0; i < simplemap.size(); ++i) {
    const InputLocation where{.file = file.string(), .entity = "frame " + std::to_string(i)};
    const auto pair = simplemap.getAsPair(i);
    if (!pair.pose || !pair.sf)
      throw InputError(where, "has no pose or no observations");
    const mrpt::poses::CPose3D robot = pair.pose->getMeanVal();
    for (const auto& observation : *pair.sf) {
      if (!observation)
        throw InputError(where, "holds an empty observation");
      mrpt::poses::CPose3D on_robot;
      observation->getSensorPose(on_robot);
      const mrpt::poses::CPose3D sensor = robot + on_robot;
      const double reach = reach_of(*observation, insert_distance);
      if (!std::isfinite(sensor.x()) || !std::isfinite(sensor.y()) || !std::isfinite(reach))
        throw InputError(where, "holds a sensor position or a range that is not a number");
      min_x = std::min(min_x, sensor.x() - reach);
      max_x = std::max(max_x, sensor.x() + reach);
      min_y = std::min(min_y, sensor.y() - reach);
      max_y = std::max(max_y, sensor.y() + reach);
    }
  }
  const double cells = (max_x - min_x) / grid.resolution * ((max_y - min_y) / grid.resolution);
  const double mib =
      cells * static_cast<double>(maps::GridMap::bytes_per_cell()) / (1024.0 * 1024.0);
  if (!(mib <= grid.max_memory_mib)) {
    char extent[160];
    std::snprintf(extent, sizeof extent, "%.6g x %.6g m", max_x - min_x, max_y - min_y);
    throw InputError({.file = file.string()},
                     std::string("the simple map's observations span ") + extent +
                         ", a grid needing more than the memory cap of " +
                         std::to_string(grid.max_memory_mib) + " MiB set by [grid] max_memory_mib");
  }
}

mrpt::maps::COccupancyGridMap2D grid_from_simplemap(const fs::path& file,
                                                    const maps::GridOptions& grid,
                                                    const RawlogOptions& options) {
  mrpt::maps::CSimpleMap simplemap;
  read_mrpt(file, "an MRPT simple map (CSimpleMap)", simplemap);
  if (simplemap.empty())
    throw InputError({.file = file.string()}, "the simple map holds no observations");
  check_simplemap_extent(file, simplemap, grid, options.simplemap_max_insert_distance);
  // pf-localization's initial extent; the grid grows as observations land outside it.
  mrpt::maps::COccupancyGridMap2D built(-10, 10, -10, 10, static_cast<float>(grid.resolution));
  auto& insertion = built.insertionOptions;
  insertion.maxDistanceInsertion = static_cast<float>(options.simplemap_max_insert_distance);
  insertion.maxOccupancyUpdateCertainty = static_cast<float>(options.simplemap_occupancy_certainty);
  insertion.considerInvalidRangesAsFreeSpace = options.simplemap_invalid_as_free;
  built.loadFromSimpleMap(simplemap);
  return built;
}

// The grid of a .gridmap or .simplemap, read in this process.
mrpt::maps::COccupancyGridMap2D read_grid(const fs::path& file, const std::string& format,
                                          const maps::GridOptions& grid,
                                          const RawlogOptions& options) {
  mrpt::maps::COccupancyGridMap2D read;
  if (format == "gridmap")
    read_mrpt(file, "an MRPT occupancy grid (COccupancyGridMap2D)", read);
  else
    read = grid_from_simplemap(file, grid, options);
  return read;
}

hycar::MemoryCap grid_cap(const maps::GridOptions& grid) {
  return {.mib = static_cast<double>(grid.max_memory_mib), .setting = "[grid] max_memory_mib"};
}

// The same in a child process under [grid] max_memory_mib (see read_within_memory_cap), which
// hands it over in MRPT's own serialisation. Into a vector, whose growth goes through operator
// new: CMemoryStream grows by realloc, whose failure at the cap MRPT reports as a failed
// assertion rather than std::bad_alloc, so that a grid read within the cap but serialised past it
// came back as an MRPT exception instead of the cap's refusal.
mrpt::maps::COccupancyGridMap2D bounded_grid(const fs::path& file, const std::string& format,
                                             const maps::GridOptions& grid,
                                             const RawlogOptions& options) {
  const std::string bytes = read_within_memory_cap(file, grid_cap(grid), [&] {
    const mrpt::maps::COccupancyGridMap2D read = read_grid(file, format, grid, options);
    std::vector<std::uint8_t> out;
    mrpt::serialization::archiveFrom(out) << read;
    return std::string(out.begin(), out.end());
  });
  mrpt::io::CMemoryStream in;
  in.assignMemoryNotOwn(bytes.data(), bytes.size());
  mrpt::maps::COccupancyGridMap2D read;
  mrpt::serialization::archiveFrom(in) >> read;
  return read;
}

// HyCAR's grid of an MRPT one, which takes more per cell and must fit the same cap.
RawlogMap from_mrpt(const fs::path& file, const std::string& format,
                    const mrpt::maps::COccupancyGridMap2D& read, const maps::GridOptions& grid) {
  const double mib = static_cast<double>(read.getSizeX()) * static_cast<double>(read.getSizeY()) *
                     static_cast<double>(maps::GridMap::bytes_per_cell()) / (1024.0 * 1024.0);
  if (mib > grid.max_memory_mib) {
    throw InputError(
        {.file = file.string()},
        "the grid is " + std::to_string(read.getSizeX()) + "x" + std::to_string(read.getSizeY()) +
            " cells and needs " + std::to_string(static_cast<long long>(std::ceil(mib))) +
            " MiB, more than the memory cap of " + std::to_string(grid.max_memory_mib) +
            " MiB set by " + grid_cap(grid).setting);
  }
  RawlogMap map;
  map.format = format;
  map.grid = maps::GridMap::from_mrpt(read, grid.robot_radius);
  if (map.grid.free_cell_count() == 0)
    throw InputError({.file = file.string()}, "the map has no free cell");
  return map;
}

}  // namespace

RawlogMap load_rawlog_map(const fs::path& file, const maps::MapsConfig& maps,
                          const RawlogOptions& options) {
  const std::string format = format_of(file);
  if (format == "dxf")
    return {.format = format, .grid = maps::Environment::build(file, maps, false).grid};
  return from_mrpt(file, format, bounded_grid(file, format, maps.grid, options), maps.grid);
}

RawlogMap load_rawlog_map_unbounded(const fs::path& file, const maps::MapsConfig& maps,
                                    const RawlogOptions& options) {
  const std::string format = format_of(file);
  if (format == "dxf")
    return {.format = format, .grid = maps::Environment::build(file, maps, false).grid};
  return from_mrpt(file, format, read_grid(file, format, maps.grid, options), maps.grid);
}

}  // namespace hycar::localizer
