#include "hycar/localizer/expected_range_table.h"

#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <mutex>
#include <numbers>
#include <sstream>
#include <string>
#include <thread>

#include "hycar/core/input_error.h"
#include "hycar/localizer/distance_field.h"
#include "hycar/localizer/table_cache.h"
#include "hycar/maps/grid_map.h"
#include "table_tiles.h"

// ThreadSanitizer, as GCC and as Clang tell it.
#if defined(__SANITIZE_THREAD__)
#define HYCAR_THREAD_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define HYCAR_THREAD_SANITIZER 1
#endif
#endif

namespace hycar::localizer {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;
// Farthest a point of a cell lies from its centre, in cells.
constexpr double kHalfDiagonal = std::numbers::sqrt2 / 2;

InputError table_error(const std::string& key, const std::string& problem) {
  return InputError({.section = "localizer", .key = key}, problem);
}

void check_parameters(double aperture, double max_range, int headings) {
  if (!(aperture >= 0 && aperture < std::numbers::pi))
    throw table_error("aperture", "must be in [0, pi) rad");
  if (!(max_range > 0) || !std::isfinite(max_range))
    throw table_error("max_range", "must be a finite number > 0");
  if (headings < 1 || headings > 65536)
    throw table_error("headings", "must be in [1, 65536]");
}

// The rays a build casts from every sample, and which of them make up each heading's cone.
// Uniform rays are shared by all headings, which is what makes wide cones affordable: a cell
// casts 2*pi / spacing rays once, not that many per heading.
struct RayFan {
  std::vector<double> dx, dy;
  std::vector<std::vector<int>> cone;  // per heading, indices into dx/dy
};

RayFan make_fan(double aperture, double max_range, double resolution, int headings) {
  RayFan fan;
  const double heading_step = kTwoPi / headings;
  // Rays no more than one cell apart at max_range, so no occupied cell slips between two.
  const double max_spacing = resolution / max_range;
  const long per_heading =
      aperture > 0 ? std::max(1L, static_cast<long>(std::ceil(heading_step / max_spacing))) : 1;
  const long uniform = per_heading * headings;
  const double spacing = kTwoPi / static_cast<double>(uniform);
  const double half = aperture / 2;
  const long half_rays = static_cast<long>(std::floor(half / spacing + 1e-9));
  // The uniform set seldom lands on the cone's edges; casting them exactly keeps a wall that
  // runs nearly along an edge from being seen late.
  const bool edges = half_rays * spacing < half - 1e-9;
  for (long j = 0; j < uniform; ++j) {
    fan.dx.push_back(std::cos(j * spacing));
    fan.dy.push_back(std::sin(j * spacing));
  }
  fan.cone.resize(headings);
  for (int k = 0; k < headings; ++k) {
    const long axis = k * per_heading;
    for (long j = -half_rays; j <= half_rays; ++j)
      fan.cone[k].push_back(static_cast<int>(((axis + j) % uniform + uniform) % uniform));
    if (edges) {
      for (const double side : {-half, half}) {
        fan.cone[k].push_back(static_cast<int>(fan.dx.size()));
        fan.dx.push_back(std::cos(k * heading_step + side));
        fan.dy.push_back(std::sin(k * heading_step + side));
      }
    }
  }
  return fan;
}

std::size_t bit_words(const maps::GridMap& grid) {
  return (grid.cell_count() + 63) / 64;
}

std::vector<std::uint64_t> free_bits_of(const maps::GridMap& grid) {
  std::vector<std::uint64_t> bits(bit_words(grid), 0);
  for (int cy = 0; cy < grid.height(); ++cy) {
    for (int cx = 0; cx < grid.width(); ++cx) {
      if (grid.is_free(cx, cy)) {
        const std::size_t i = grid.index(cx, cy);
        bits[i / 64] |= std::uint64_t{1} << (i % 64);
      }
    }
  }
  return bits;
}

constexpr int kTile = ExpectedRangeTable::kTile;
using table_tiles::kTileSamples;
using table_tiles::tile_values;

// A tile's ranges and its samples' states.
std::size_t tile_bytes(int headings) {
  return tile_values(headings) * sizeof(std::uint16_t) + kTileSamples;
}

// How a stride lays the samples out: their count, the tiles they fall in, and which tiles hold
// a free sample (the only ones ever filled).
struct Layout {
  int stride = 1;
  int samples_x = 0;
  int samples_y = 0;
  int tiles_x = 0;
  int tiles_y = 0;
  std::vector<std::uint8_t> tile_has_free;
  std::size_t free_tiles = 0;
  std::size_t free_samples = 0;
  std::size_t bytes = 0;  // the whole table's
};

Layout layout_for(const maps::GridMap& grid, int stride, int headings) {
  Layout l;
  l.stride = stride;
  l.samples_x = (grid.width() + stride - 1) / stride;
  l.samples_y = (grid.height() + stride - 1) / stride;
  l.tiles_x = (l.samples_x + kTile - 1) / kTile;
  l.tiles_y = (l.samples_y + kTile - 1) / kTile;
  l.tile_has_free.assign(static_cast<std::size_t>(l.tiles_x) * l.tiles_y, 0);
  for (int sy = 0; sy < l.samples_y; ++sy) {
    for (int sx = 0; sx < l.samples_x; ++sx) {
      if (grid.is_free(sx * stride, sy * stride)) {
        l.tile_has_free[static_cast<std::size_t>(sy / kTile) * l.tiles_x + sx / kTile] = 1;
        ++l.free_samples;
      }
    }
  }
  l.free_tiles = static_cast<std::size_t>(
      std::count(l.tile_has_free.begin(), l.tile_has_free.end(), std::uint8_t{1}));
  l.bytes = l.free_tiles * tile_bytes(headings) + l.tile_has_free.size() * sizeof(void*) +
            bit_words(grid) * sizeof(std::uint64_t);
  return l;
}

Layout choose_layout(const maps::GridMap& grid, int headings, std::size_t max_bytes) {
  Layout l;
  for (int stride = 1; stride <= ExpectedRangeTable::kMaxStride; ++stride) {
    l = layout_for(grid, stride, headings);
    if (l.bytes <= max_bytes)
      return l;
  }
  std::ostringstream msg;
  msg << "the expected-range table needs " << l.bytes << " bytes even at cell stride "
      << ExpectedRangeTable::kMaxStride << ", more than the memory cap of " << max_bytes
      << " bytes; raise the cap, or use fewer headings or a coarser grid";
  throw table_error("max_memory", msg.str());
}

}  // namespace

struct ExpectedRangeTable::Filler {
  DistanceField field;
  RayFan fan;
  double limit;     // max_range in cells
  double to_units;  // stored units per cell

  // One sample's ranges for every heading, from its cell (cx, cy).
  void fill(int cx, int cy, std::uint16_t* out, std::vector<double>& ray) const {
    // Padded coordinates of the cell centre.
    const double ox = cx + 1.5, oy = cy + 1.5;
    // Open space all round: every ray runs to the limit, which the row already says.
    if (field.clearance(cx + 1, cy + 1) - kHalfDiagonal >= limit)
      return;
    ray.resize(fan.dx.size());
    for (std::size_t j = 0; j < ray.size(); ++j)
      ray[j] = field.march(ox, oy, fan.dx[j], fan.dy[j], limit);
    for (std::size_t k = 0; k < fan.cone.size(); ++k) {
      double nearest = limit;
      for (const int j : fan.cone[k])
        nearest = std::min(nearest, ray[j]);
      out[k] = static_cast<std::uint16_t>(std::lround(nearest * to_units));
    }
  }
};

std::unique_ptr<ExpectedRangeTable> ExpectedRangeTable::on_demand(
    const maps::GridMap& grid, double aperture, double max_range, int headings,
    std::size_t max_bytes, const std::filesystem::path& cache_dir) {
  check_parameters(aperture, max_range, headings);
  const Layout layout = choose_layout(grid, headings, max_bytes);
  std::unique_ptr<ExpectedRangeTable> table(new ExpectedRangeTable());
  ExpectedRangeTable& t = *table;
  t.width_ = grid.width();
  t.height_ = grid.height();
  t.resolution_ = grid.resolution();
  t.inv_resolution_ = 1.0 / grid.resolution();
  t.unit_ = max_range / 65535.0;
  t.x_min_ = grid.x_min();
  t.y_min_ = grid.y_min();
  t.aperture_ = aperture;
  t.max_range_ = max_range;
  t.headings_ = headings;
  t.max_bytes_ = max_bytes;
  t.stride_ = layout.stride;
  t.samples_x_ = layout.samples_x;
  t.samples_y_ = layout.samples_y;
  t.tiles_x_ = layout.tiles_x;
  t.tiles_y_ = layout.tiles_y;
  t.free_bits_ = free_bits_of(grid);
  t.tiles_ = std::make_unique<std::atomic<Tile*>[]>(layout.tile_has_free.size());
  t.tile_has_free_ = layout.tile_has_free;
  t.needed_ = layout.free_samples;
  if (!cache_dir.empty()) {
    t.cache_dir_ = cache_dir;
    t.cache_file_ = TableCache(cache_dir).file_for(grid, aperture, max_range, headings, max_bytes);
  }
  if (t.needed_ > 0) {
    const double limit = max_range / grid.resolution();
    t.filler_ = std::make_shared<const Filler>(
        Filler{.field = DistanceField(grid),
               .fan = make_fan(aperture, max_range, grid.resolution(), headings),
               .limit = limit,
               .to_units = 65535.0 / limit});
  }
  return table;
}

std::unique_ptr<ExpectedRangeTable> ExpectedRangeTable::build(const maps::GridMap& grid,
                                                              double aperture, double max_range,
                                                              int headings, std::size_t max_bytes) {
  auto table = on_demand(grid, aperture, max_range, headings, max_bytes);
  table->fill_all();
  return table;
}

ExpectedRangeTable::~ExpectedRangeTable() {
  if (!tiles_)
    return;
  for (std::size_t t = 0; t < static_cast<std::size_t>(tiles_x_) * tiles_y_; ++t)
    delete tiles_[t].load(std::memory_order_relaxed);
}

ExpectedRangeTable::Tile& ExpectedRangeTable::tile_at(std::size_t t) const {
  if (Tile* tile = tiles_[t].load(std::memory_order_acquire))
    return *tile;
  auto made = std::make_unique<Tile>();
  made->ranges = std::make_unique_for_overwrite<std::uint16_t[]>(tile_values(headings_));
  // Every range at the cap: a sample in open space all round is filled by leaving it so, and the
  // occupied samples a tile holds read so in the cache file.
  std::fill_n(made->ranges.get(), tile_values(headings_), std::uint16_t{65535});
  made->state = std::make_unique<std::atomic<std::uint8_t>[]>(kTileSamples);
  Tile* expected = nullptr;
  if (!tiles_[t].compare_exchange_strong(expected, made.get(), std::memory_order_acq_rel))
    return *expected;  // another thread was first
  made_.fetch_add(1, std::memory_order_relaxed);
  return *made.release();
}

void ExpectedRangeTable::write_sample(const Filler& filler, Tile& tile, std::size_t row, int sx,
                                      int sy, std::vector<double>& ray) const {
  filler.fill(sx * stride_, sy * stride_,
              tile.ranges.get() + row * static_cast<std::size_t>(headings_), ray);
  tile.state[row].store(kReady, std::memory_order_release);
}

void ExpectedRangeTable::fill_sample(Tile& tile, std::size_t row, int sx, int sy) const {
  std::uint8_t missing = kMissing;
  if (!tile.state[row].compare_exchange_strong(missing, kFilling, std::memory_order_acq_rel)) {
    // Another thread is filling it, for some microseconds.
    while (tile.state[row].load(std::memory_order_acquire) != kReady)
      std::this_thread::yield();
    return;
  }
  // A sample is missing, so the filler is still there: it goes only once the last is in.
  const std::shared_ptr<const Filler> f = filler();
  std::vector<double> ray;
  write_sample(*f, tile, row, sx, sy, ray);
  count_filled(1);
}

void ExpectedRangeTable::count_filled(std::size_t n) const {
  if (n == 0 || filled_.fetch_add(n, std::memory_order_acq_rel) + n != needed_)
    return;
  {
    std::lock_guard lock(fill_mutex_);
    filler_.reset();  // no sample is missing: the distance field's memory goes back
  }
  if (!cache_dir_.empty())
    TableCache(cache_dir_).store(*this, cache_file_);
}

std::shared_ptr<const ExpectedRangeTable::Filler> ExpectedRangeTable::filler() const {
  std::lock_guard lock(fill_mutex_);
  return filler_;
}

void ExpectedRangeTable::fill_samples(std::vector<SampleRef> samples) const {
  std::sort(samples.begin(), samples.end());
  samples.erase(std::unique(samples.begin(), samples.end()), samples.end());
  std::vector<Tile*> tiles(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i)
    tiles[i] = &tile_at(samples[i].tile);
  const std::shared_ptr<const Filler> f = filler();
  if (samples.empty() || !f)
    return;
  std::atomic<std::size_t> filled{0};
  const auto fill = [&](const cv::Range& range) {
    std::vector<double> ray;
    std::size_t mine = 0;
    for (int i = range.start; i < range.end; ++i) {
      const SampleRef& s = samples[static_cast<std::size_t>(i)];
      std::uint8_t missing = kMissing;
      // A sample another thread has claimed is that thread's to finish.
      if (!tiles[i]->state[s.row].compare_exchange_strong(missing, kFilling,
                                                          std::memory_order_acq_rel))
        continue;
      write_sample(*f, *tiles[i], s.row, s.sx, s.sy, ray);
      ++mine;
    }
    filled.fetch_add(mine, std::memory_order_relaxed);
  };
  const cv::Range all(0, static_cast<int>(samples.size()));
#if defined(HYCAR_THREAD_SANITIZER)
  // OpenCV's TBB pool hands the samples out and joins through atomics and futexes an
  // uninstrumented library does not show ThreadSanitizer, which then reports every sample
  // written as a race. An instrumented build fills them on the calling thread: same samples,
  // slower.
  fill(all);
#else
  cv::parallel_for_(all, fill);
#endif
  count_filled(filled.load(std::memory_order_relaxed));
}

void ExpectedRangeTable::fill_all() const {
  if (complete())
    return;
  if (!cache_file_.empty()) {
    std::ifstream in(cache_file_, std::ios::binary);
    if (in && load_tiles(in))
      return;
  }
  std::vector<SampleRef> missing;
  for (int sy = 0; sy < samples_y_; ++sy) {
    for (int sx = 0; sx < samples_x_; ++sx) {
      if (sample_free(sx, sy))
        add_if_missing(sx, sy, missing);
    }
  }
  fill_samples(std::move(missing));
}

void ExpectedRangeTable::prepare(const std::vector<mrpt::math::TPoint2D>& points) const {
  if (complete())
    return;
  std::vector<SampleRef> missing;
  for (const mrpt::math::TPoint2D& p : points) {
    const double fx = (p.x - x_min_) * inv_resolution_, fy = (p.y - y_min_) * inv_resolution_;
    // As lookup tests it; also false for NaN.
    if (!(fx >= 0 && fy >= 0 && fx < width_ && fy < height_))
      continue;
    const int cx = static_cast<int>(fx), cy = static_cast<int>(fy);
    if (!cell_free(cx, cy))
      continue;
    int sx = cx, sy = cy;
    if (stride_ != 1 && !nearest_sample(cx, cy, sx, sy))
      continue;
    add_if_missing(sx, sy, missing);
  }
  fill_samples(std::move(missing));
}

void ExpectedRangeTable::add_if_missing(int sx, int sy, std::vector<SampleRef>& missing) const {
  const std::size_t t = static_cast<std::size_t>(sy / kTile) * tiles_x_ + sx / kTile;
  const std::size_t r = static_cast<std::size_t>(sy % kTile) * kTile + sx % kTile;
  const Tile* tile = tiles_[t].load(std::memory_order_acquire);
  if (!tile || tile->state[r].load(std::memory_order_acquire) != kReady)
    missing.push_back({t, r, sx, sy});
}

bool ExpectedRangeTable::nearest_sample(int cx, int cy, int& sx_out, int& sy_out) const {
  // The free sample nearest to the cell, among the samples of the surrounding blocks; none when
  // all of them are occupied (a passage narrower than the stride).
  const int sx0 = cx / stride_;
  const int sy0 = cy / stride_;
  bool found = false;
  long best_d2 = std::numeric_limits<long>::max();
  for (int sy = std::max(0, sy0 - 1); sy <= std::min(samples_y_ - 1, sy0 + 2); ++sy) {
    for (int sx = std::max(0, sx0 - 1); sx <= std::min(samples_x_ - 1, sx0 + 2); ++sx) {
      if (!sample_free(sx, sy))
        continue;
      const long ddx = static_cast<long>(sx) * stride_ - cx;
      const long ddy = static_cast<long>(sy) * stride_ - cy;
      if (ddx * ddx + ddy * ddy < best_d2) {
        best_d2 = ddx * ddx + ddy * ddy;
        sx_out = sx;
        sy_out = sy;
        found = true;
      }
    }
  }
  return found;
}

double ExpectedRangeTable::lookup_strided(int cx, int cy, double heading) const {
  int sx = 0, sy = 0;
  return nearest_sample(cx, cy, sx, sy) ? range_at(sample_row(sx, sy), heading) : 0.0;
}

std::size_t ExpectedRangeTable::bytes() const {
  const std::size_t tiles = static_cast<std::size_t>(tiles_x_) * tiles_y_;
  return made_.load(std::memory_order_acquire) * tile_bytes(headings_) + tiles * sizeof(tiles_[0]) +
         free_bits_.size() * sizeof(std::uint64_t);
}

}  // namespace hycar::localizer
