#include "hycar/localizer/table_cache.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <mutex>
#include <system_error>

#include "hycar/core/atomic_file.h"
#include "hycar/localizer/expected_range_table.h"
#include "hycar/localizer/localizer_options.h"
#include "hycar/maps/grid_map.h"

namespace hycar::localizer {
namespace {

template <class T>
std::uint64_t mix(std::uint64_t h, const T& value) {
  return TableCache::digest(&value, sizeof value, h);
}

// A directory from the environment, when the variable holds an absolute path (the XDG base
// directory specification says a relative one is to be ignored).
std::filesystem::path from_environment(const char* variable) {
  const char* value = std::getenv(variable);
  if (value == nullptr || *value == '\0')
    return {};
  const std::filesystem::path p(value);
  return p.is_absolute() ? p : std::filesystem::path();
}

}  // namespace

std::filesystem::path table_cache_directory(const LocalizerOptions& options) {
  switch (options.table_cache) {
    case TableCacheMode::Off:
      return {};
    case TableCacheMode::Dir:
      return options.table_cache_dir;
    case TableCacheMode::User:
      break;
  }
  const char* off = std::getenv("HYCAR_TABLE_CACHE");
  if (off != nullptr && std::strcmp(off, "off") == 0)
    return {};
  if (const auto xdg = from_environment("XDG_CACHE_HOME"); !xdg.empty())
    return xdg / "hycar";
  if (const auto home = from_environment("HOME"); !home.empty())
    return home / ".cache" / "hycar";
  return {};
}

std::uint64_t TableCache::digest(const void* data, std::size_t size, std::uint64_t h) {
  constexpr std::uint64_t kPrime = 1099511628211ull;
  const auto* bytes = static_cast<const unsigned char*>(data);
  std::size_t i = 0;
  for (; i + 8 <= size; i += 8) {
    std::uint64_t word;
    std::memcpy(&word, bytes + i, 8);
    h = (h ^ word) * kPrime;
  }
  for (; i < size; ++i)
    h = (h ^ bytes[i]) * kPrime;
  return h;
}

std::uint64_t TableCache::fingerprint(const maps::GridMap& grid, double aperture, double max_range,
                                      int headings, std::size_t max_bytes) {
  std::uint64_t h = digest(grid.free_cells().data(), grid.free_cells().size());
  h = mix(h, grid.width());
  h = mix(h, grid.height());
  h = mix(h, grid.resolution());
  h = mix(h, grid.x_min());
  h = mix(h, grid.y_min());
  h = mix(h, aperture);
  h = mix(h, max_range);
  h = mix(h, headings);
  return mix(h, static_cast<std::uint64_t>(max_bytes));
}

std::filesystem::path TableCache::file_for(const maps::GridMap& grid, double aperture,
                                           double max_range, int headings,
                                           std::size_t max_bytes) const {
  char name[64];
  std::snprintf(
      name, sizeof name, "expected-ranges-%016llx.bin",
      static_cast<unsigned long long>(fingerprint(grid, aperture, max_range, headings, max_bytes)));
  return dir_ / name;
}

std::shared_ptr<const ExpectedRangeTable> TableCache::load(const maps::GridMap& grid,
                                                           double aperture, double max_range,
                                                           int headings,
                                                           std::size_t max_bytes) const {
  std::ifstream in(file_for(grid, aperture, max_range, headings, max_bytes), std::ios::binary);
  if (!in)
    return nullptr;
  return ExpectedRangeTable::read(in, grid, aperture, max_range, headings, max_bytes);
}

void TableCache::store(const ExpectedRangeTable& table, const maps::GridMap& grid) const {
  store(table, file_for(grid, table.aperture(), table.max_range(), table.headings(),
                        table.max_bytes_cap()));
}

void TableCache::store(const ExpectedRangeTable& table, const std::filesystem::path& file) const {
  // The temporary name is per process: two threads of one must not write it at once.
  static std::mutex mutex;
  std::lock_guard lock(mutex);
  try {
    std::error_code ec;
    std::filesystem::create_directories(dir_, ec);
    write_atomically(file, [&](std::ostream& out) { table.write(out); });
  } catch (const std::exception& e) {
    std::cerr << "warning: expected-range table cache " << dir_.string()
              << ": cannot keep the table (" << e.what() << "); the next run builds it again\n";
  }
}

}  // namespace hycar::localizer
