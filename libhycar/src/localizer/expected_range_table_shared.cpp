// ExpectedRangeTable::shared: the process-wide keeping of the last tables made, so that the
// runs of a batch share one table per map and sensor.
#include <future>
#include <mutex>
#include <utility>
#include <vector>

#include "hycar/localizer/expected_range_table.h"
#include "hycar/localizer/table_cache.h"
#include "hycar/maps/grid_map.h"

namespace hycar::localizer {

namespace {

// Everything a table depends on: the grid's geometry and cells, and the build parameters.
struct TableKey {
  int width, height;
  double resolution, x_min, y_min, aperture, max_range;
  int headings;
  std::size_t max_bytes;
  std::uint64_t cells_hash;

  bool operator==(const TableKey&) const = default;
};

TableKey key_of(const maps::GridMap& grid, double aperture, double max_range, int headings,
                std::size_t max_bytes) {
  // The fingerprint may collide; the geometry fields guard further.
  return {
      grid.width(),      grid.height(),
      grid.resolution(), grid.x_min(),
      grid.y_min(),      aperture,
      max_range,         headings,
      max_bytes,         TableCache::fingerprint(grid, aperture, max_range, headings, max_bytes)};
}

}  // namespace

std::shared_ptr<const ExpectedRangeTable> ExpectedRangeTable::shared(
    const maps::GridMap& grid, double aperture, double max_range, int headings,
    std::size_t max_bytes, const std::filesystem::path& cache_dir) {
  using Table = std::shared_ptr<const ExpectedRangeTable>;
  constexpr std::size_t kKept = 4;
  static std::mutex mutex;
  // A table being made is kept too, as the future of its result: the runs of a batch start
  // together, and each would otherwise make the same table.
  static std::vector<std::pair<TableKey, std::shared_future<Table>>> kept;
  const TableKey key = key_of(grid, aperture, max_range, headings, max_bytes);
  std::promise<Table> promise;
  {
    std::unique_lock lock(mutex);
    for (const auto& [k, result] : kept) {
      if (k == key) {
        const std::shared_future<Table> wait = result;
        lock.unlock();
        return wait.get();
      }
    }
    if (kept.size() == kKept)
      kept.erase(kept.begin());
    kept.emplace_back(key, promise.get_future().share());
  }
  try {
    const Table table = on_demand(grid, aperture, max_range, headings, max_bytes, cache_dir);
    promise.set_value(table);
    return table;
  } catch (...) {
    // The threads already waiting get the same error; later callers try again.
    {
      std::lock_guard lock(mutex);
      std::erase_if(kept, [&](const auto& entry) { return entry.first == key; });
    }
    promise.set_exception(std::current_exception());
    throw;
  }
}

}  // namespace hycar::localizer
