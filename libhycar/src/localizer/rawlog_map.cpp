#include "hycar/localizer/rawlog_map.h"

#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/io/CMemoryStream.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/maps/CSimpleMap.h>
#include <mrpt/serialization/CArchive.h>

#include <algorithm>
#include <cctype>
#include <cmath>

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

mrpt::maps::COccupancyGridMap2D grid_from_simplemap(const fs::path& file,
                                                    const maps::GridOptions& grid,
                                                    const RawlogOptions& options) {
  mrpt::maps::CSimpleMap simplemap;
  read_mrpt(file, "an MRPT simple map (CSimpleMap)", simplemap);
  if (simplemap.empty())
    throw InputError({.file = file.string()}, "the simple map holds no observations");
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
// hands it over in MRPT's own serialisation.
mrpt::maps::COccupancyGridMap2D bounded_grid(const fs::path& file, const std::string& format,
                                             const maps::GridOptions& grid,
                                             const RawlogOptions& options) {
  const std::string bytes = read_within_memory_cap(file, grid_cap(grid), [&] {
    const mrpt::maps::COccupancyGridMap2D read = read_grid(file, format, grid, options);
    mrpt::io::CMemoryStream out;
    mrpt::serialization::archiveFrom(out) << read;
    return std::string(static_cast<const char*>(out.getRawBufferData()),
                       static_cast<std::size_t>(out.getTotalBytesCount()));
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
