#include "hycar/localizer/expected_range_table.h"

#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <future>
#include <istream>
#include <limits>
#include <mutex>
#include <numbers>
#include <ostream>
#include <sstream>
#include <string>

#include "hycar/core/input_error.h"
#include "hycar/localizer/distance_field.h"
#include "hycar/localizer/table_cache.h"
#include "hycar/maps/grid_map.h"

namespace hycar::localizer {
namespace {

constexpr std::uint32_t kNoSlot = 0xffffffffu;  // ExpectedRangeTable's own marker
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

struct Layout {
  int stride = 1;
  int samples_x = 0;
  int samples_y = 0;
  std::size_t free_samples = 0;
  std::size_t bytes = 0;
};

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

Layout layout_for(const maps::GridMap& grid, int stride, int headings) {
  Layout l;
  l.stride = stride;
  l.samples_x = (grid.width() + stride - 1) / stride;
  l.samples_y = (grid.height() + stride - 1) / stride;
  for (int sy = 0; sy < l.samples_y; ++sy) {
    for (int sx = 0; sx < l.samples_x; ++sx)
      l.free_samples += grid.is_free(sx * stride, sy * stride) ? 1 : 0;
  }
  const std::size_t samples = static_cast<std::size_t>(l.samples_x) * l.samples_y;
  l.bytes = l.free_samples * static_cast<std::size_t>(headings) * sizeof(std::uint16_t) +
            samples * sizeof(std::uint32_t) + bit_words(grid) * sizeof(std::uint64_t);
  return l;
}

Layout choose_layout(const maps::GridMap& grid, int headings, std::size_t max_bytes) {
  Layout l;
  for (int stride = 1; stride <= ExpectedRangeTable::kMaxStride; ++stride) {
    l = layout_for(grid, stride, headings);
    if (l.bytes <= max_bytes && l.free_samples < kNoSlot)
      return l;
  }
  std::ostringstream msg;
  msg << "the expected-range table needs " << l.bytes << " bytes even at cell stride "
      << ExpectedRangeTable::kMaxStride << ", more than the memory cap of " << max_bytes
      << " bytes; raise the cap, or use fewer headings or a coarser grid";
  throw table_error("max_memory", msg.str());
}

}  // namespace

ExpectedRangeTable ExpectedRangeTable::build(const maps::GridMap& grid, double aperture,
                                             double max_range, int headings,
                                             std::size_t max_bytes) {
  check_parameters(aperture, max_range, headings);
  const Layout layout = choose_layout(grid, headings, max_bytes);

  ExpectedRangeTable table;
  table.width_ = grid.width();
  table.height_ = grid.height();
  table.resolution_ = grid.resolution();
  table.inv_resolution_ = 1.0 / grid.resolution();
  table.unit_ = max_range / 65535.0;
  table.x_min_ = grid.x_min();
  table.y_min_ = grid.y_min();
  table.aperture_ = aperture;
  table.max_range_ = max_range;
  table.headings_ = headings;
  table.max_bytes_ = max_bytes;
  table.stride_ = layout.stride;
  table.samples_x_ = layout.samples_x;
  table.samples_y_ = layout.samples_y;

  table.free_bits_ = free_bits_of(grid);

  std::vector<cv::Point> samples;
  samples.reserve(layout.free_samples);
  table.slots_.assign(static_cast<std::size_t>(layout.samples_x) * layout.samples_y, kNoSlot);
  for (int sy = 0; sy < layout.samples_y; ++sy) {
    for (int sx = 0; sx < layout.samples_x; ++sx) {
      if (grid.is_free(sx * layout.stride, sy * layout.stride)) {
        table.slots_[static_cast<std::size_t>(sy) * layout.samples_x + sx] =
            static_cast<std::uint32_t>(samples.size());
        samples.emplace_back(sx * layout.stride, sy * layout.stride);
      }
    }
  }

  const RayFan fan = make_fan(aperture, max_range, grid.resolution(), headings);
  const DistanceField field(grid);
  const double limit = max_range / grid.resolution();
  const double to_units = 65535.0 / limit;
  table.ranges_.assign(samples.size() * static_cast<std::size_t>(headings), 65535);

  const auto fill = [&](const cv::Range& r) {
    std::vector<double> ray(fan.dx.size());
    for (int s = r.start; s < r.end; ++s) {
      // Padded coordinates of the sample's cell centre.
      const double ox = samples[s].x + 1.5;
      const double oy = samples[s].y + 1.5;
      std::uint16_t* out = table.ranges_.data() + static_cast<std::size_t>(s) * headings;
      // Open space all round: every ray runs to the limit, the table already says so.
      if (field.clearance(samples[s].x + 1, samples[s].y + 1) - kHalfDiagonal >= limit)
        continue;
      for (std::size_t j = 0; j < ray.size(); ++j)
        ray[j] = field.march(ox, oy, fan.dx[j], fan.dy[j], limit);
      for (int k = 0; k < headings; ++k) {
        double nearest = limit;
        for (const int j : fan.cone[k])
          nearest = std::min(nearest, ray[j]);
        out[k] = static_cast<std::uint16_t>(std::lround(nearest * to_units));
      }
    }
  };
  const cv::Range all(0, static_cast<int>(samples.size()));
#if defined(__SANITIZE_THREAD__)
  // OpenCV's TBB pool hands the rows out and joins through atomics and futexes an uninstrumented
  // library does not show ThreadSanitizer, which then reports every row written as a race. An
  // instrumented build fills the table on the calling thread: same table, a few times slower.
  fill(all);
#else
  cv::parallel_for_(all, fill);
#endif
  return table;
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
  // A table being built is kept too, as the future of its result: the runs of a batch start
  // together, and each would otherwise build the same table on the same cores.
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
    Table table;
    if (!cache_dir.empty()) {
      const TableCache cache(cache_dir);
      table = cache.load(grid, aperture, max_range, headings, max_bytes);
      if (!table) {
        table = std::make_shared<const ExpectedRangeTable>(
            build(grid, aperture, max_range, headings, max_bytes));
        cache.store(*table, grid);
      }
    } else {
      table = std::make_shared<const ExpectedRangeTable>(
          build(grid, aperture, max_range, headings, max_bytes));
    }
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

// The file format: this header, then free_bits_, slots_ and ranges_ as stored in memory.
struct FileHeader {
  char magic[8] = {'H', 'Y', 'C', 'E', 'R', 'T', '0', '1'};  // the last two: format version
  std::uint32_t byte_order = 0x01020304;
  std::int32_t width, height, headings, stride, samples_x, samples_y;
  double resolution, x_min, y_min, aperture, max_range;
  std::uint64_t max_bytes, free_words, slots, ranges;
  std::uint64_t ranges_hash;  // of the range data, which nothing else checks
};

template <class T>
void write_vector(std::ostream& out, const std::vector<T>& v) {
  out.write(reinterpret_cast<const char*>(v.data()),
            static_cast<std::streamsize>(v.size() * sizeof(T)));
}

template <class T>
bool read_vector(std::istream& in, std::vector<T>& v, std::uint64_t count) {
  v.resize(count);
  const auto bytes = static_cast<std::streamsize>(count * sizeof(T));
  in.read(reinterpret_cast<char*>(v.data()), bytes);
  return in.gcount() == bytes;
}

}  // namespace

void ExpectedRangeTable::write(std::ostream& out) const {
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
      .slots = slots_.size(),
      .ranges = ranges_.size(),
      .ranges_hash = TableCache::digest(ranges_.data(), ranges_.size() * sizeof(std::uint16_t)),
  };
  out.write(reinterpret_cast<const char*>(&h), sizeof h);
  write_vector(out, free_bits_);
  write_vector(out, slots_);
  write_vector(out, ranges_);
}

std::shared_ptr<const ExpectedRangeTable> ExpectedRangeTable::read(std::istream& in,
                                                                   const maps::GridMap& grid,
                                                                   double aperture,
                                                                   double max_range, int headings,
                                                                   std::size_t max_bytes) {
  const FileHeader ours{};
  FileHeader h{};
  in.read(reinterpret_cast<char*>(&h), sizeof h);
  if (in.gcount() != sizeof h || std::memcmp(h.magic, ours.magic, sizeof h.magic) != 0 ||
      h.byte_order != ours.byte_order)
    return nullptr;
  // Built for this grid and these parameters, and so with the stride a build would choose:
  // checked before any size from the file is trusted for an allocation.
  if (h.width != grid.width() || h.height != grid.height() || h.resolution != grid.resolution() ||
      h.x_min != grid.x_min() || h.y_min != grid.y_min() || h.aperture != aperture ||
      h.max_range != max_range || h.headings != headings || h.max_bytes != max_bytes)
    return nullptr;
  Layout layout;
  try {
    layout = choose_layout(grid, headings, max_bytes);
  } catch (const InputError&) {
    return nullptr;
  }
  if (h.stride != layout.stride || h.samples_x != layout.samples_x ||
      h.samples_y != layout.samples_y || h.free_words != bit_words(grid) ||
      h.slots != static_cast<std::uint64_t>(layout.samples_x) * layout.samples_y ||
      h.ranges != layout.free_samples * static_cast<std::uint64_t>(headings))
    return nullptr;

  auto table = std::make_shared<ExpectedRangeTable>();
  if (!read_vector(in, table->free_bits_, h.free_words) ||
      !read_vector(in, table->slots_, h.slots) || !read_vector(in, table->ranges_, h.ranges))
    return nullptr;
  if (table->free_bits_ != free_bits_of(grid) ||
      TableCache::digest(table->ranges_.data(), table->ranges_.size() * sizeof(std::uint16_t)) !=
          h.ranges_hash)
    return nullptr;
  // Every free sample has its own row, in scan order, as build assigns them.
  std::uint32_t next = 0;
  for (int sy = 0; sy < layout.samples_y; ++sy) {
    for (int sx = 0; sx < layout.samples_x; ++sx) {
      const std::uint32_t slot =
          table->slots_[static_cast<std::size_t>(sy) * layout.samples_x + sx];
      const bool free = grid.is_free(sx * layout.stride, sy * layout.stride);
      if (slot != (free ? next : kNoSlot))
        return nullptr;
      next += free ? 1 : 0;
    }
  }
  table->width_ = h.width;
  table->height_ = h.height;
  table->resolution_ = h.resolution;
  table->inv_resolution_ = 1.0 / h.resolution;
  table->unit_ = h.max_range / 65535.0;
  table->x_min_ = h.x_min;
  table->y_min_ = h.y_min;
  table->aperture_ = h.aperture;
  table->max_range_ = h.max_range;
  table->headings_ = h.headings;
  table->max_bytes_ = h.max_bytes;
  table->stride_ = h.stride;
  table->samples_x_ = h.samples_x;
  table->samples_y_ = h.samples_y;
  return table;
}

bool ExpectedRangeTable::cell_free(int cx, int cy) const {
  const std::size_t i = static_cast<std::size_t>(cy) * width_ + cx;
  return (free_bits_[i / 64] >> (i % 64)) & 1;
}

// The free sample nearest to the cell, among the samples of the surrounding blocks; -1 when all
// of them are occupied (a passage narrower than the stride).
long ExpectedRangeTable::nearest_slot(int cx, int cy) const {
  if (stride_ == 1)
    return slots_[static_cast<std::size_t>(cy) * samples_x_ + cx];
  const int sx0 = cx / stride_;
  const int sy0 = cy / stride_;
  long best = -1;
  long best_d2 = std::numeric_limits<long>::max();
  for (int sy = std::max(0, sy0 - 1); sy <= std::min(samples_y_ - 1, sy0 + 2); ++sy) {
    for (int sx = std::max(0, sx0 - 1); sx <= std::min(samples_x_ - 1, sx0 + 2); ++sx) {
      const std::uint32_t slot = slots_[static_cast<std::size_t>(sy) * samples_x_ + sx];
      if (slot == kNoSlot)
        continue;
      const long ddx = sx * stride_ - cx;
      const long ddy = sy * stride_ - cy;
      if (ddx * ddx + ddy * ddy < best_d2) {
        best_d2 = ddx * ddx + ddy * ddy;
        best = slot;
      }
    }
  }
  return best;
}

double ExpectedRangeTable::lookup_strided(int cx, int cy, double heading) const {
  if (!cell_free(cx, cy))
    return 0;
  const long slot = nearest_slot(cx, cy);
  return slot < 0 ? 0.0 : range_at(static_cast<std::uint32_t>(slot), heading);
}

std::size_t ExpectedRangeTable::bytes() const {
  return ranges_.size() * sizeof(std::uint16_t) + slots_.size() * sizeof(std::uint32_t) +
         free_bits_.size() * sizeof(std::uint64_t);
}

}  // namespace hycar::localizer
