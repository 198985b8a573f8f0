#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "hycar/deliberative/obstacle_overlay.h"
#include "hycar/functional/cone_raster.h"
#include "hycar/functional/map_update_input.h"
#include "hycar/functional/sparse_cells.h"

namespace hycar::maps {
class GridMap;
}

namespace hycar::functional {

// The functional layer's map updater: turns the sonar echoes the map does not explain into
// ObstacleOverlay obstacles for the planners, and takes them out again once the readings pass
// through where they were.
//
// An inverse sonar model in log-odds on the map's own grid. Each reading's cone gives free
// evidence to the cells short of its range; an unmapped reading also gives hit evidence to the
// cells of its arc at the range, except those another cone of the same update saw through (a
// sonar answers with the nearest echo in its cone, so a cell inside a longer reading's cone is
// empty). What no cone clears stays ambiguous: the arc cells beside an obstacle that only this
// cone sees (up to about 10 cm at half a metre) take hits too, until a cone from elsewhere
// sees through them.
// Echoes the map explains add nothing: the map already has that wall. Evidence decays linearly
// towards unknown, so that what is no longer seen is eventually forgotten and a moving
// obstacle leaves no ghost walls. A cell joins the overlay at `enter` and leaves it below
// `leave`; map cells that are not free never hold evidence, so walls never become overlay
// obstacles, and the map itself is never written.
//
// Cost: per update, the cells of each cone up to the range used (a scanline over the cone, see
// for_each_cell) and the overlay's current obstacles; decay
// is applied lazily to the cells an update touches, so cells out of sight cost nothing. 24 bytes
// per cell of the 64 x 64 tiles a cone has reached, nothing elsewhere.
class MapUpdater {
 public:
  struct Options {
    // Log-odds an arc cell gains from one unmapped echo (p 0.71). An echo only says that
    // something lies somewhere on an arc up to half a metre wide, so one alone must not make an
    // obstacle: three consistent cycles reach `enter`.
    double hit = 0.9;
    // Log-odds a cell loses each time a cone sees through it (p 0.35). A reading is the nearest
    // echo, so this is strong evidence, but not so strong that one specular long reading wipes
    // an obstacle: four passes take a saturated cell out of the overlay.
    double clear = -0.6;
    // Bounds of the evidence. The lower one lets a cell seen empty many times resist a
    // spurious echo or two while costing a new box only one extra cycle; the upper one bounds
    // how long a removed obstacle lingers (clear passes or decay from there to `leave`).
    double min_log_odds = -1.5;
    double max_log_odds = 3.0;
    // Hysteresis (p 0.88 in, p 0.65 out): a cell hovering at one threshold would otherwise
    // flicker in and out of the overlay and make the planners replan every cycle.
    double enter = 2.0;
    double leave = 0.6;
    // Log-odds per second every cell drifts towards 0 (unknown): what no reading refreshes is
    // forgotten, a saturated obstacle leaves the overlay (max_log_odds - leave) / decay = 4.8 s
    // after it was last seen.
    double decay_per_second = 0.5;
    // The same for the cells held by hold_obstacles(), what the robot re-planned round: 0, they
    // stay until a cone sees through them. A detour takes longer than the fast decay: a doorway
    // found shut was forgotten while the robot drove round, and the next re-plan sent it back to
    // the closed door (modified.ini, 10 runs: 3 reached their goal without holding, 7 with
    // held cells fading in 48 s, 10 held until seen through).
    // Clear evidence takes a held cell out as fast as any other, so a cart that blocked the way
    // and went is forgotten once the robot looks there again.
    double held_decay_per_second = 0.0;
    // Echoes and cones beyond this range are not used (m): at 0.8 m a 30 degree arc is 42 cm
    // wide and locates little, and the planners only need what the robot is about to meet.
    double max_range_used = 0.8;
    // How far a reading that met nothing clears its cone (m): a sonar misses surfaces it meets
    // at a glancing angle, so "no echo" proves less than a short echo does.
    double max_reading_clear = 0.5;
    // A reading within this of the mount's max_range met nothing (m).
    double max_reading_margin = 0.005;
    // Thickness of the arc given hit evidence (m), centred on the measured range; free evidence
    // stops at its near side. Three cells at 1 cm: the range plus the localizer's centimetre of
    // pose error either side. The sonar's own noise is left to average out over cycles rather
    // than to widen every arc.
    double arc_width = 0.03;
    // How much farther short of the arc free evidence stops for a held cell, as a fraction of
    // the range: two standard deviations of the paper sonar's 5 % range noise. Without it, one
    // echo in three from a held doorway block 65 cm off read long enough to see through its
    // face, the cones of the robot driving round wore the block out of the overlay, and the
    // next re-plan sent it back to the shut door (modified.ini runs 064 and 095, 22 re-plans
    // and a timeout). Only held cells: a moving obstacle's trail is still seen through at
    // once. The cost: a held obstacle that went is cleared only by readings that reach 10 %
    // past it, from nearer or past its sides.
    double held_clear_margin = 0.10;
  };

  // The grid must outlive the updater. Throws std::invalid_argument for inconsistent options
  // (hit <= 0, clear >= 0, thresholds outside the bounds or leave >= enter, negative ranges).
  MapUpdater(const maps::GridMap& grid, const Options& options);

  // Folds one cycle's readings in. Returns whether the overlay changed.
  bool update(const MapUpdateInput& input);
  // Holds every cell now in the overlay: each fades at held_decay_per_second until it leaves
  // the overlay. For when the path was found blocked and the robot is sent round.
  void hold_obstacles();
  // Forgets every cell's evidence and empties the overlay: for when the pose the readings were
  // placed from turns out wrong.
  void forget();

  // The overlay as of the last update, immutable, for the planners. Re-made (a copy of the
  // overlay's layers, about 3 bytes a cell) only when the overlay changed since the last call,
  // so publishing an unchanged overlay costs one reference count.
  std::shared_ptr<const deliberative::ObstacleOverlay> snapshot();

  const deliberative::ObstacleOverlay& overlay() const { return overlay_; }
  // A cell's evidence as of the last update (0: unknown).
  double log_odds(int cx, int cy) const;
  const Options& options() const { return options_; }

 private:
  struct Cell {
    double stamp = 0;  // time log_odds was last brought up to date, s
    float log_odds = 0;
    // Updates that last touched the cell and last gave it free evidence (0: never). Marks
    // instead of flags, so that nothing needs resetting between updates.
    std::uint32_t touched = 0;
    std::uint32_t cleared = 0;
    bool held = false;  // fades at held_decay_per_second while in the overlay
  };

  ConeRing cone(const mrpt::math::TPose2D& pose, const SensorMount& mount, double inner,
                double outer) const;
  void clear_cone(const mrpt::math::TPose2D& pose, const SonarObservation& reading);
  void hit_arc(const mrpt::math::TPose2D& pose, const SonarObservation& reading);
  Cell* evidence_cell(int cx, int cy);
  void touch(Cell& cell, std::size_t index);
  void decay(Cell& cell) const;
  void settle();
  void set_obstacle(std::size_t index, bool obstacle);

  const maps::GridMap& grid_;
  Options options_;
  deliberative::ObstacleOverlay overlay_;
  std::shared_ptr<const deliberative::ObstacleOverlay> snapshot_;
  SparseCells<Cell> cells_;               // evidence where a cone has reached
  std::vector<std::uint32_t> touched_;    // this update's cells, each once
  std::vector<std::uint32_t> obstacles_;  // the overlay's cells
  std::uint32_t update_ = 0;
  double now_ = 0;
};

}  // namespace hycar::functional
