// ExpectedRangeTable's file format, for the table cache: write, read, and loading a file's
// samples into a table.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <istream>
#include <memory>
#include <ostream>
#include <vector>

#include "hycar/core/input_error.h"
#include "hycar/localizer/expected_range_table.h"
#include "hycar/localizer/table_cache.h"
#include "table_tiles.h"

namespace hycar::localizer {

using table_tiles::kTileSamples;
using table_tiles::tile_values;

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

}  // namespace hycar::localizer
