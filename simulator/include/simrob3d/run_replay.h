#pragma once

#include <mrpt/math/TPose2D.h>

#include <filesystem>
#include <map>
#include <memory>
#include <vector>

#include "hycar/maps/environment.h"
#include "simrob3d/controller_api.h"
#include "simrob3d/cycle_observer.h"
#include "simrob3d/range_sensor.h"
#include "simrob3d/scenario.h"
#include "simrob3d/world.h"

namespace simrob3d {

// A finished run as its files tell it, to be shown again (hycar view RUN_DIR): the scenario of
// its config.ini, per cycle of cycles.csv the time, the robot's true pose and the readings, and
// what the observers drew of it when it was recorded with its drawing (drawing.txt).
// The obstacles are not in the files: they move by their waypoints and events alone, so a
// world built from the scenario and stepped with the robot carried along its recorded poses
// puts them where they were. Seeking back builds that world again from the start.
class RunReplay {
 public:
  // InputError naming the file for a run directory without a readable cycles.csv, or one whose
  // columns do not fit the scenario's sensors.
  RunReplay(Scenario scenario, const std::filesystem::path& run_dir);

  int cycles() const { return static_cast<int>(cycles_.size()); }
  double time_of(int cycle) const { return cycles_[static_cast<std::size_t>(cycle)].time; }
  // The first cycle at or after `time` (the last for a later time).
  int cycle_at(double time) const;
  const Scenario& scenario() const { return scenario_; }
  const std::vector<RangeSensorSpec>& sensors() const { return sensors_; }
  const hycar::maps::Environment& map() const { return *map_; }

  // The world as it stood at `cycle`, stepping on from where it is, or again from the start for
  // an earlier cycle.
  const World& world_at(int cycle);
  // The cycle as the simulator handed it to its observers (valid until the next call).
  const CycleRecord& record(int cycle);
  // What the observers drew at the last drawn cycle up to `cycle`: the estimate, plans and
  // overlay of the run's controller; nothing for a run recorded without its drawing.
  const FrameDrawing& drawing(int cycle) const;

 private:
  struct Cycle {
    double time;
    mrpt::math::TPose2D truth;
    std::vector<SR3_Reading> readings;
  };
  void restart();

  Scenario scenario_;
  std::vector<RangeSensorSpec> sensors_;
  std::unique_ptr<hycar::maps::Environment> map_;
  std::vector<Cycle> cycles_;
  std::map<int, FrameDrawing> drawings_;  // by cycle, from drawing.txt
  std::unique_ptr<World> world_;
  int world_cycle_ = 0;  // the cycle world_ stands at
  SR3_SensorFrame frame_{};
  CycleRecord record_;
};

}  // namespace simrob3d
