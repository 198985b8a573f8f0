#include "hycar/localizer/expected_range_table.h"

#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <future>
#include <istream>
#include <limits>
#include <mutex>
#include <numbers>
#include <ostream>
#include <sstream>
#include <string>
#include <thread>

#include "hycar/core/input_error.h"
#include "hycar/localizer/distance_field.h"
#include "hycar/localizer/table_cache.h"
#include "hycar/maps/grid_map.h"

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

constexpr std::size_t kTileSamples = static_cast<std::size_t>(kTile) * kTile;

std::size_t tile_values(int headings) {
  return kTileSamples * static_cast<std::size_t>(headings);
}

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

namespace {

// The file format: this header, free_bits_, one byte per tile (1: it holds a free sample), then
// those tiles' ranges in tile order.
struct FileHeader {
  char magic[8] = {'H', 'Y', 'C', 'E', 'R', 'T', '0', '3'};  // the last two: format version
  std::uint32_t byte_order = 0x01020304;
  std::int32_t width, height, headings, stride, samples_x, samples_y;
  double resolution, x_min, y_min, aperture, max_range;
  std::uint64_t max_bytes, free_words, tiles, filled;
  std::uint64_t ranges_hash;  // of the range data, which nothing else checks
};

template <class T>
void write_array(std::ostream& out, const T* data, std::size_t count) {
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(count * sizeof(T)));
}

template <class T>
bool read_array(std::istream& in, T* data, std::size_t count) {
  const auto bytes = static_cast<std::streamsize>(count * sizeof(T));
  in.read(reinterpret_cast<char*>(data), bytes);
  return in.gcount() == bytes;
}

}  // namespace

void ExpectedRangeTable::write(std::ostream& out) const {
  fill_all();
  const std::size_t tiles = static_cast<std::size_t>(tiles_x_) * tiles_y_;
  const std::size_t values = tile_values(headings_);
  std::vector<std::uint8_t> filled(tiles, 0);
  std::uint64_t hash = TableCache::kDigestStart;
  // Complete: every tile with a free sample is made.
  for (std::size_t t = 0; t < tiles; ++t) {
    if (const Tile* tile = tiles_[t].load(std::memory_order_acquire); tile && tile_has_free_[t]) {
      filled[t] = 1;
      hash = TableCache::digest(tile->ranges.get(), values * sizeof(std::uint16_t), hash);
    }
  }
  const FileHeader h{
      .width = width_,
      .height = height_,
      .headings = headings_,
      .stride = stride_,
      .samples_x = samples_x_,
      .samples_y = samples_y_,
      .resolution = resolution_,
      .x_min = x_min_,
      .y_min = y_min_,
      .aperture = aperture_,
      .max_range = max_range_,
      .max_bytes = max_bytes_,
      .free_words = free_bits_.size(),
      .tiles = tiles,
      .filled = needed_,
      .ranges_hash = hash,
  };
  out.write(reinterpret_cast<const char*>(&h), sizeof h);
  write_array(out, free_bits_.data(), free_bits_.size());
  write_array(out, filled.data(), filled.size());
  for (std::size_t t = 0; t < tiles; ++t) {
    if (filled[t])
      write_array(out, tiles_[t].load(std::memory_order_acquire)->ranges.get(), values);
  }
}

std::unique_ptr<ExpectedRangeTable> ExpectedRangeTable::read(std::istream& in,
                                                             const maps::GridMap& grid,
                                                             double aperture, double max_range,
                                                             int headings, std::size_t max_bytes) {
  std::unique_ptr<ExpectedRangeTable> table;
  try {
    table = on_demand(grid, aperture, max_range, headings, max_bytes);
  } catch (const InputError&) {
    return nullptr;
  }
  return table->load_tiles(in) ? std::move(table) : nullptr;
}

bool ExpectedRangeTable::load_tiles(std::istream& in) const {
  const FileHeader ours{};
  FileHeader h{};
  in.read(reinterpret_cast<char*>(&h), sizeof h);
  if (in.gcount() != sizeof h || std::memcmp(h.magic, ours.magic, sizeof h.magic) != 0 ||
      h.byte_order != ours.byte_order)
    return false;
  // Made from this grid with these parameters, and so with this layout: checked before any
  // size from the file is trusted for an allocation.
  const std::size_t tiles = static_cast<std::size_t>(tiles_x_) * tiles_y_;
  if (h.width != width_ || h.height != height_ || h.resolution != resolution_ ||
      h.x_min != x_min_ || h.y_min != y_min_ || h.aperture != aperture_ ||
      h.max_range != max_range_ || h.headings != headings_ || h.max_bytes != max_bytes_ ||
      h.stride != stride_ || h.samples_x != samples_x_ || h.samples_y != samples_y_ ||
      h.free_words != free_bits_.size() || h.tiles != tiles || h.filled != needed_)
    return false;
  std::vector<std::uint64_t> bits(free_bits_.size());
  std::vector<std::uint8_t> filled(tiles);
  if (!read_array(in, bits.data(), bits.size()) || bits != free_bits_ ||
      !read_array(in, filled.data(), filled.size()))
    return false;
  // Exactly the tiles with a free sample, as a whole table has them.
  if (filled != tile_has_free_)
    return false;
  const std::size_t values = tile_values(headings_);
  std::uint64_t hash = TableCache::kDigestStart;
  std::vector<std::unique_ptr<std::uint16_t[]>> read_tiles(tiles);
  for (std::size_t i = 0; i < tiles; ++i) {
    if (!filled[i])
      continue;
    read_tiles[i] = std::make_unique_for_overwrite<std::uint16_t[]>(values);
    if (!read_array(in, read_tiles[i].get(), values))
      return false;
    hash = TableCache::digest(read_tiles[i].get(), values * sizeof(std::uint16_t), hash);
  }
  if (hash != h.ranges_hash)
    return false;
  // The file's samples hold what filling them here would: the ones already filled stay.
  std::size_t loaded = 0;
  for (std::size_t i = 0; i < tiles; ++i) {
    if (!read_tiles[i])
      continue;
    Tile& tile = tile_at(i);
    const int tx = static_cast<int>(i % tiles_x_), ty = static_cast<int>(i / tiles_x_);
    for (std::size_t r = 0; r < kTileSamples; ++r) {
      const int sx = tx * kTile + static_cast<int>(r % kTile);
      const int sy = ty * kTile + static_cast<int>(r / kTile);
      std::uint8_t missing = kMissing;
      if (sx >= samples_x_ || sy >= samples_y_ || !sample_free(sx, sy) ||
          !tile.state[r].compare_exchange_strong(missing, kFilling, std::memory_order_acq_rel))
        continue;
      const std::size_t at = r * static_cast<std::size_t>(headings_);
      std::copy_n(read_tiles[i].get() + at, headings_, tile.ranges.get() + at);
      tile.state[r].store(kReady, std::memory_order_release);
      ++loaded;
    }
  }
  // The last sample in lets the filler go; the file is not written again, as it holds them.
  if (filled_.fetch_add(loaded, std::memory_order_acq_rel) + loaded == needed_ && loaded > 0) {
    std::lock_guard lock(fill_mutex_);
    filler_.reset();
  }
  return true;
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
