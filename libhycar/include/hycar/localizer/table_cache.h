#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>

namespace hycar::maps {
class GridMap;
}

namespace hycar::localizer {

class ExpectedRangeTable;
struct LocalizerOptions;

// The directory the options keep tables in, or an empty path for none. The user's cache is
// $XDG_CACHE_HOME/hycar, else $HOME/.cache/hycar, and none when the environment has neither or
// sets HYCAR_TABLE_CACHE=off, so that one switch turns the cache off for every run of a process.
std::filesystem::path table_cache_directory(const LocalizerOptions& options);

// Expected-range tables kept on disk between processes: a table for a large map takes tens of
// seconds to build, and every run of a scenario builds the same one again.
//
// One file per grid and parameter set, named by their fingerprint. A file is used only when
// the table it holds was built for exactly this grid (compared cell by cell) and these
// parameters and its range data are intact; anything else is rebuilt and replaced. Files are
// written under a temporary name and renamed, so a reader never sees half of one, and two
// processes filling the same cache at once both end up with a whole file.
class TableCache {
 public:
  explicit TableCache(std::filesystem::path dir) : dir_(std::move(dir)) {}

  // The cached table, or nullptr when there is none for these inputs (or it is unusable).
  std::shared_ptr<const ExpectedRangeTable> load(const maps::GridMap& grid, double aperture,
                                                 double max_range, int headings,
                                                 std::size_t max_bytes) const;
  // Keeps the table, creating the directory if needed. A cache that cannot be written costs
  // the next run a build, not this one its result: a warning on stderr, no exception.
  void store(const ExpectedRangeTable& table, const maps::GridMap& grid) const;
  // The same, into a file named by file_for.
  void store(const ExpectedRangeTable& table, const std::filesystem::path& file) const;

  std::filesystem::path file_for(const maps::GridMap& grid, double aperture, double max_range,
                                 int headings, std::size_t max_bytes) const;

  // FNV-1a over bytes, continuing from `h`, eight at a time: the digests of the cache, which
  // must catch a damaged file or another grid, not an adversary.
  static constexpr std::uint64_t kDigestStart = 1469598103934665603ull;
  static std::uint64_t digest(const void* data, std::size_t size, std::uint64_t h = kDigestStart);
  // A 64-bit digest of the grid's geometry and cells and the build parameters.
  static std::uint64_t fingerprint(const maps::GridMap& grid, double aperture, double max_range,
                                   int headings, std::size_t max_bytes);

 private:
  std::filesystem::path dir_;
};

}  // namespace hycar::localizer
