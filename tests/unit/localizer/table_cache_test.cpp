#include "hycar/localizer/table_cache.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "hycar/core/input_error.h"
#include "hycar/localizer/expected_range_table.h"
#include "hycar/localizer/localizer_options.h"
#include "hycar/maps/grid_map.h"
#include "support/sonar_robot.h"
#include "support/temp_dir.h"

using hycar::localizer::ExpectedRangeTable;
using hycar::localizer::TableCache;
using hycar::maps::GridMap;

namespace {

constexpr double kTableAperture = std::numbers::pi / 6;
constexpr double kTableRange = 1.0;
constexpr int kTableHeadings = 72;
constexpr std::size_t kNoMemoryCap = std::numeric_limits<std::size_t>::max();

// The L-room without its pillar: the same geometry, other cells.
GridMap without_pillar() {
  hycar::maps::PolygonWithHoles p = hycar::test::l_room().free_space().front();
  p.holes.clear();
  return hycar::test::grid_of(hycar::maps::PolygonMap({p}));
}

// The L-room with one more occupied cell, (27, 13), which no coarse table samples: only the
// occupancy bits tell the two apart.
GridMap with_speck() {
  hycar::maps::PolygonWithHoles p = hycar::test::l_room().free_space().front();
  p.holes.push_back(mrpt::math::TPolygon2D(
      std::vector<mrpt::math::TPoint2D>{{0.50, 0.22}, {0.50, 0.24}, {0.52, 0.24}, {0.52, 0.22}}));
  return hycar::test::grid_of(hycar::maps::PolygonMap({p}));
}

// Whether two tables answer alike everywhere a particle could ask.
bool same_answers(const ExpectedRangeTable& a, const ExpectedRangeTable& b, const GridMap& g) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> x(g.x_min(), g.x_min() + g.width() * g.resolution());
  std::uniform_real_distribution<double> y(g.y_min(), g.y_min() + g.height() * g.resolution());
  std::uniform_real_distribution<double> heading(-std::numbers::pi, std::numbers::pi);
  for (int i = 0; i < 20000; ++i) {
    const double px = x(rng), py = y(rng), ph = heading(rng);
    if (a.expected(px, py, ph) != b.expected(px, py, ph))
      return false;
  }
  return a.bytes() == b.bytes() && a.stride() == b.stride();
}

}  // namespace

TEST_CASE("table cache: a stored table comes back as the same table", "[localizer]") {
  const hycar::test::TempDir dir;
  const GridMap g = hycar::test::grid_of(hycar::test::l_room());
  const auto built =
      ExpectedRangeTable::build(g, kTableAperture, kTableRange, kTableHeadings, kNoMemoryCap);
  const TableCache cache(dir.path() / "tables");
  CHECK(cache.load(g, kTableAperture, kTableRange, kTableHeadings, kNoMemoryCap) == nullptr);
  cache.store(*built, g);
  REQUIRE(std::filesystem::exists(
      cache.file_for(g, kTableAperture, kTableRange, kTableHeadings, kNoMemoryCap)));
  const auto loaded = cache.load(g, kTableAperture, kTableRange, kTableHeadings, kNoMemoryCap);
  REQUIRE(loaded != nullptr);
  CHECK(same_answers(*built, *loaded, g));

  SECTION("at a coarser stride too") {
    const std::size_t cap = built->bytes() / 3;
    const auto coarse =
        ExpectedRangeTable::build(g, kTableAperture, kTableRange, kTableHeadings, cap);
    REQUIRE(coarse->stride() > 1);
    cache.store(*coarse, g);
    const auto back = cache.load(g, kTableAperture, kTableRange, kTableHeadings, cap);
    REQUIRE(back != nullptr);
    CHECK(same_answers(*coarse, *back, g));
  }
}

TEST_CASE("table cache: a table is used only for its own grid and parameters", "[localizer]") {
  const GridMap g = hycar::test::grid_of(hycar::test::l_room());
  const auto built =
      ExpectedRangeTable::build(g, kTableAperture, kTableRange, kTableHeadings, kNoMemoryCap);
  std::stringstream bytes;
  built->write(bytes);
  const std::string file = bytes.str();
  const auto read = [&](const std::string& data, const GridMap& grid, double aperture, double range,
                        int headings) {
    std::istringstream in(data);
    return ExpectedRangeTable::read(in, grid, aperture, range, headings, kNoMemoryCap);
  };
  REQUIRE(read(file, g, kTableAperture, kTableRange, kTableHeadings) != nullptr);
  // Read as if the fingerprint had collided: the cells themselves are compared.
  const GridMap other = without_pillar();
  REQUIRE(other.width() == g.width());
  REQUIRE(other.height() == g.height());
  CHECK(read(file, other, kTableAperture, kTableRange, kTableHeadings) == nullptr);
  CHECK(read(file, g, kTableAperture / 2, kTableRange, kTableHeadings) == nullptr);
  CHECK(read(file, g, kTableAperture, 2 * kTableRange, kTableHeadings) == nullptr);
  CHECK(read(file, g, kTableAperture, kTableRange, 36) == nullptr);
  {
    std::istringstream in(file);
    CHECK(ExpectedRangeTable::read(in, g, kTableAperture, kTableRange, kTableHeadings,
                                   built->bytes() / 3) == nullptr);
  }
  {
    const GridMap speck = with_speck();
    REQUIRE(speck.free_cell_count() + 1 == g.free_cell_count());
    REQUIRE_FALSE(speck.is_free(27, 13));
    const std::size_t cap = built->bytes() / 3;
    std::stringstream coarse;
    ExpectedRangeTable::build(g, kTableAperture, kTableRange, kTableHeadings, cap)->write(coarse);
    std::istringstream same(coarse.str()), other_cells(coarse.str());
    CHECK(ExpectedRangeTable::read(same, g, kTableAperture, kTableRange, kTableHeadings, cap) !=
          nullptr);
    CHECK(ExpectedRangeTable::read(other_cells, speck, kTableAperture, kTableRange, kTableHeadings,
                                   cap) == nullptr);
  }
  CHECK(TableCache::fingerprint(g, kTableAperture, kTableRange, kTableHeadings, kNoMemoryCap) !=
        TableCache::fingerprint(other, kTableAperture, kTableRange, kTableHeadings, kNoMemoryCap));

  SECTION("a damaged or truncated file is not used") {
    std::string damaged = file;
    damaged[damaged.size() - 5] ^= 0x10;  // in the range data, which only the hash covers
    CHECK(read(damaged, g, kTableAperture, kTableRange, kTableHeadings) == nullptr);
    CHECK(read(file.substr(0, file.size() - 1), g, kTableAperture, kTableRange, kTableHeadings) ==
          nullptr);
    CHECK(read(file.substr(0, 40), g, kTableAperture, kTableRange, kTableHeadings) == nullptr);
    CHECK(read("", g, kTableAperture, kTableRange, kTableHeadings) == nullptr);
    std::string other_magic = file;
    other_magic[0] = 'X';
    CHECK(read(other_magic, g, kTableAperture, kTableRange, kTableHeadings) == nullptr);
  }
}

TEST_CASE("table cache: shared tables fill the cache, and a damaged entry is rebuilt",
          "[localizer]") {
  const hycar::test::TempDir dir;
  // A grid of its own, so that no table an earlier test kept in this process answers first.
  const GridMap g = hycar::test::grid_of(hycar::test::l_room(), 0.025);
  const TableCache cache(dir.path());
  const auto file = cache.file_for(g, kTableAperture, kTableRange, kTableHeadings, kNoMemoryCap);
  const auto table = ExpectedRangeTable::shared(g, kTableAperture, kTableRange, kTableHeadings,
                                                kNoMemoryCap, dir.path());
  // Written once its last tile is in, not before: a table with missing tiles is not the table.
  CHECK(table->expected(0.3, 0.3, 0.0) > 0);
  CHECK_FALSE(table->complete());
  CHECK_FALSE(std::filesystem::exists(file));
  table->fill_all();
  REQUIRE(std::filesystem::exists(file));
  const auto size = std::filesystem::file_size(file);
  {
    std::ofstream out(file, std::ios::binary | std::ios::in | std::ios::out);
    out.seekp(static_cast<std::streamoff>(size) - 3);
    out.put('\x7f');
  }
  CHECK(cache.load(g, kTableAperture, kTableRange, kTableHeadings, kNoMemoryCap) == nullptr);
  cache.store(
      *ExpectedRangeTable::build(g, kTableAperture, kTableRange, kTableHeadings, kNoMemoryCap), g);
  const auto back = cache.load(g, kTableAperture, kTableRange, kTableHeadings, kNoMemoryCap);
  REQUIRE(back != nullptr);
  CHECK(same_answers(*table, *back, g));
  // Only the table: no temporary left behind.
  CHECK(dir.files() == std::vector<std::string>{file.filename().string()});
}

TEST_CASE("table cache: a cache that cannot be written costs a warning, not the run",
          "[localizer]") {
  const GridMap g = hycar::test::grid_of(hycar::test::l_room());
  const auto built =
      ExpectedRangeTable::build(g, kTableAperture, kTableRange, kTableHeadings, kNoMemoryCap);
  const TableCache cache("/proc/hycar-no-such-cache");
  std::ostringstream said;
  std::streambuf* const stderr_buffer = std::cerr.rdbuf(said.rdbuf());
  CHECK_NOTHROW(cache.store(*built, g));
  std::cerr.rdbuf(stderr_buffer);
  // One line, naming the directory.
  const std::string warning = said.str();
  CHECK_THAT(warning, Catch::StartsWith("warning: expected-range table cache "
                                        "/proc/hycar-no-such-cache"));
  CHECK(std::count(warning.begin(), warning.end(), '\n') == 1);
  CHECK(cache.load(g, kTableAperture, kTableRange, kTableHeadings, kNoMemoryCap) == nullptr);
}

namespace {

// Sets an environment variable for the scope of one check, and puts the old value back.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name))
      old_ = old;
    if (value)
      ::setenv(name, value, 1);
    else
      ::unsetenv(name);
  }
  ~ScopedEnv() {
    if (old_)
      ::setenv(name_, old_->c_str(), 1);
    else
      ::unsetenv(name_);
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

}  // namespace

TEST_CASE("table cache: by default in the user's cache directory, off by one switch",
          "[localizer]") {
  using hycar::localizer::LocalizerOptions;
  using hycar::localizer::table_cache_directory;
  using hycar::localizer::TableCacheMode;
  LocalizerOptions o;
  REQUIRE(o.table_cache == TableCacheMode::User);
  const ScopedEnv no_switch("HYCAR_TABLE_CACHE", nullptr);
  {
    const ScopedEnv xdg("XDG_CACHE_HOME", "/var/cache/someone");
    CHECK(table_cache_directory(o) == "/var/cache/someone/hycar");
    const ScopedEnv off("HYCAR_TABLE_CACHE", "off");
    CHECK(table_cache_directory(o).empty());
  }
  {
    // A relative XDG_CACHE_HOME is to be ignored; then the home directory's .cache.
    const ScopedEnv xdg("XDG_CACHE_HOME", "relative/cache");
    const ScopedEnv home("HOME", "/home/someone");
    CHECK(table_cache_directory(o) == "/home/someone/.cache/hycar");
    const ScopedEnv no_home("HOME", nullptr);
    CHECK(table_cache_directory(o).empty());
  }
  o.table_cache = TableCacheMode::Off;
  CHECK(table_cache_directory(o).empty());
  o.table_cache = TableCacheMode::Dir;
  o.table_cache_dir = "tables";
  CHECK(table_cache_directory(o) == "tables");
  o.table_cache_dir.clear();
  CHECK_THROWS_AS(o.validate(), hycar::InputError);
}

TEST_CASE("table cache: a whole table is read from the cache, tiles never are", "[localizer]") {
  const hycar::test::TempDir dir;
  const GridMap g = hycar::test::grid_of(hycar::test::l_room(), 0.02);
  const auto whole =
      ExpectedRangeTable::build(g, kTableAperture, kTableRange, kTableHeadings, kNoMemoryCap);
  const TableCache cache(dir.path());
  const auto file = cache.file_for(g, kTableAperture, kTableRange, kTableHeadings, kNoMemoryCap);

  SECTION("a kept table fills a new one") {
    cache.store(*whole, g);
    const auto table = ExpectedRangeTable::on_demand(g, kTableAperture, kTableRange, kTableHeadings,
                                                     kNoMemoryCap, dir.path());
    // A lookup fills its tile here and leaves the file alone.
    CHECK(table->expected(0.3, 0.3, 0.5) == whole->expected(0.3, 0.3, 0.5));
    CHECK_FALSE(table->complete());
    table->fill_all();
    CHECK(table->complete());
    CHECK(same_answers(*whole, *table, g));
  }
  SECTION("a damaged file is filled afresh and written again") {
    cache.store(*whole, g);
    const auto size = std::filesystem::file_size(file);
    {
      std::ofstream out(file, std::ios::binary | std::ios::in | std::ios::out);
      out.seekp(static_cast<std::streamoff>(size) - 7);
      out.put('\x55');
    }
    REQUIRE(cache.load(g, kTableAperture, kTableRange, kTableHeadings, kNoMemoryCap) == nullptr);
    const auto table = ExpectedRangeTable::on_demand(g, kTableAperture, kTableRange, kTableHeadings,
                                                     kNoMemoryCap, dir.path());
    table->fill_all();
    CHECK(same_answers(*whole, *table, g));
    CHECK(cache.load(g, kTableAperture, kTableRange, kTableHeadings, kNoMemoryCap) != nullptr);
  }
}
