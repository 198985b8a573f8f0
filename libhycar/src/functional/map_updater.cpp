#include "hycar/functional/map_updater.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "hycar/maps/grid_map.h"

namespace hycar::functional {

namespace {

// A beam (aperture 0) holds no cell centre; widened to 2 degrees it clears the cells along it.
// Cones wider than this bound are narrowed to keep the wedge convex (cone_raster.h).
constexpr double kMinHalfAperture = std::numbers::pi / 180;
constexpr double kMaxHalfAperture = std::numbers::pi / 2 - 1e-3;

void require(bool ok, const char* what) {
  if (!ok)
    throw std::invalid_argument(std::string("map updater options: ") + what);
}

void validate(const MapUpdater::Options& o) {
  require(o.hit > 0, "hit must be > 0");
  require(o.clear < 0, "clear must be < 0");
  require(o.min_log_odds <= 0 && o.max_log_odds > 0, "need min_log_odds <= 0 < max_log_odds");
  require(o.leave < o.enter, "leave must be < enter");
  require(o.leave > o.min_log_odds && o.enter <= o.max_log_odds,
          "leave and enter must lie within (min_log_odds, max_log_odds]");
  require(o.decay_per_second >= 0 && o.held_decay_per_second >= 0,
          "decay_per_second and held_decay_per_second must be >= 0");
  require(o.max_range_used > 0 && o.max_reading_clear >= 0 && o.max_reading_margin >= 0 &&
              o.arc_width > 0,
          "ranges must be >= 0 (max_range_used and arc_width > 0)");
  require(o.held_clear_margin >= 0 && o.held_clear_margin < 1,
          "held_clear_margin must lie in [0, 1)");
}

bool met_nothing(const SonarObservation& r, const MapUpdater::Options& o) {
  return r.range >= r.mount.max_range - o.max_reading_margin;
}

}  // namespace

MapUpdater::MapUpdater(const maps::GridMap& grid, const Options& options)
    : grid_(grid), options_(options), overlay_(grid), cells_(grid.width(), grid.height()) {
  validate(options_);
}

bool MapUpdater::update(const MapUpdateInput& input) {
  const std::uint64_t version = overlay_.version();
  ++update_;
  now_ = std::max(now_, input.time);
  // Every cone's free evidence first, so that the arcs can tell which of their cells another
  // cone of this update saw through.
  for (const SonarObservation& r : input.readings)
    clear_cone(input.pose, r);
  for (const SonarObservation& r : input.readings) {
    if (r.unmapped)
      hit_arc(input.pose, r);
  }
  settle();
  return overlay_.version() != version;
}

std::shared_ptr<const deliberative::ObstacleOverlay> MapUpdater::snapshot() {
  if (!snapshot_ || snapshot_->version() != overlay_.version())
    snapshot_ = std::make_shared<const deliberative::ObstacleOverlay>(overlay_);
  return snapshot_;
}

double MapUpdater::log_odds(int cx, int cy) const {
  if (!grid_.inside(cx, cy))
    return 0;
  Cell cell = cells_.get(cx, cy);
  decay(cell);
  return cell.log_odds;
}

ConeRing MapUpdater::cone(const mrpt::math::TPose2D& pose, const SensorMount& mount, double inner,
                          double outer) const {
  const double c = std::cos(pose.phi), s = std::sin(pose.phi);
  const double x = pose.x + c * mount.x - s * mount.y;
  const double y = pose.y + s * mount.x + c * mount.y;
  const double res = grid_.resolution();
  return {.x = (x - grid_.x_min()) / res,
          .y = (y - grid_.y_min()) / res,
          .heading = pose.phi + mount.theta,
          .half_aperture = std::clamp(mount.aperture / 2, kMinHalfAperture, kMaxHalfAperture),
          .inner = inner / res,
          .outer = outer / res};
}

void MapUpdater::clear_cone(const mrpt::math::TPose2D& pose, const SonarObservation& reading) {
  const bool nothing = met_nothing(reading, options_);
  const double reach =
      nothing ? options_.max_reading_clear : reading.range - options_.arc_width / 2;
  const double outer = std::min(reach, options_.max_range_used);
  if (outer <= 0)
    return;
  // Held cells only short of the range noise: a "no echo" reading has no range to be wrong by.
  const double held_reach =
      nothing ? outer : std::clamp(reach - options_.held_clear_margin * reading.range, 0.0, outer);
  const ConeRing ring = cone(pose, reading.mount, 0, outer);
  const double held_reach2 = std::pow(held_reach / grid_.resolution(), 2);
  for_each_cell(ring, grid_.width(), grid_.height(), [&](int cx, int cy) {
    Cell* cell = evidence_cell(cx, cy);
    if (!cell)
      return;
    if (cell->held) {
      const double dx = cx + 0.5 - ring.x, dy = cy + 0.5 - ring.y;
      if (dx * dx + dy * dy > held_reach2)
        return;
    }
    touch(*cell, grid_.index(cx, cy));
    cell->log_odds =
        static_cast<float>(std::max(options_.min_log_odds, cell->log_odds + options_.clear));
    cell->cleared = update_;
  });
}

void MapUpdater::hit_arc(const mrpt::math::TPose2D& pose, const SonarObservation& reading) {
  if (met_nothing(reading, options_) || reading.range > options_.max_range_used)
    return;
  const double half = options_.arc_width / 2;
  for_each_cell(
      cone(pose, reading.mount, std::max(0.0, reading.range - half), reading.range + half),
      grid_.width(), grid_.height(), [&](int cx, int cy) {
        Cell* cell = evidence_cell(cx, cy);
        // Another cone of this update saw through it: empty, whatever this arc says.
        if (!cell || cell->cleared == update_)
          return;
        touch(*cell, grid_.index(cx, cy));
        cell->log_odds =
            static_cast<float>(std::min(options_.max_log_odds, cell->log_odds + options_.hit));
      });
}

MapUpdater::Cell* MapUpdater::evidence_cell(int cx, int cy) {
  // Walls and the outside hold no evidence: the map already says what they are.
  return grid_.is_free(cx, cy) ? &cells_.at(cx, cy) : nullptr;
}

void MapUpdater::touch(Cell& cell, std::size_t index) {
  if (cell.touched == update_)
    return;
  decay(cell);
  cell.touched = update_;
  touched_.push_back(static_cast<std::uint32_t>(index));
}

void MapUpdater::decay(Cell& cell) const {
  const double elapsed = now_ - cell.stamp;
  cell.stamp = now_;
  if (elapsed <= 0 || cell.log_odds == 0)
    return;
  const double rate = cell.held ? options_.held_decay_per_second : options_.decay_per_second;
  const double left = std::abs(cell.log_odds) - rate * elapsed;
  cell.log_odds = left <= 0 ? 0.0f : static_cast<float>(std::copysign(left, cell.log_odds));
}

// Applies the hysteresis to the cells this update touched, and lets the overlay's other cells
// decay: only they can cross a threshold without a reading (decay never raises evidence).
void MapUpdater::settle() {
  for (const std::uint32_t i : obstacles_) {
    Cell& cell = cells_.at(i);
    if (cell.touched == update_)
      continue;
    decay(cell);
    if (cell.log_odds < options_.leave)
      set_obstacle(i, false);
  }
  for (const std::uint32_t i : touched_) {
    const double l = cells_.at(i).log_odds;
    if (overlay_.is_obstacle(i) && l < options_.leave) {
      set_obstacle(i, false);
    } else if (!overlay_.is_obstacle(i) && l >= options_.enter) {
      set_obstacle(i, true);
      obstacles_.push_back(i);
    }
  }
  std::erase_if(obstacles_, [&](std::uint32_t i) { return !overlay_.is_obstacle(i); });
  touched_.clear();
}

void MapUpdater::hold_obstacles() {
  for (const std::uint32_t i : obstacles_) {
    // Brought up to date at the old rate first: holding changes only what comes after.
    Cell& cell = cells_.at(i);
    decay(cell);
    cell.held = true;
  }
}

void MapUpdater::forget() {
  cells_.clear();
  overlay_.clear();
  obstacles_.clear();
  touched_.clear();
}

void MapUpdater::set_obstacle(std::size_t index, bool obstacle) {
  if (!obstacle)
    cells_.at(index).held = false;
  const int w = grid_.width();
  const int cx = static_cast<int>(index % w), cy = static_cast<int>(index / w);
  if (obstacle)
    overlay_.add_cell(cx, cy);
  else
    overlay_.remove_cell(cx, cy);
}

}  // namespace hycar::functional
