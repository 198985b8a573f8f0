#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <vector>

#include "simrob3d/cycle_observer.h"
#include "simrob3d/range_sensor.h"
#include "simrob3d/world.h"

namespace hycar::maps {
struct Environment;
}

namespace simrob3d {

struct Scenario;

// What watches a run frame by frame: the run's top-down or 3-D video, a live window. The
// simulator hands it the world as it stands before each cycle steps and what the observers
// draw of that cycle; it never steers the run.
class FrameSink {
 public:
  virtual ~FrameSink() = default;
  // Whether `cycle` gets a frame: the controller's drawing is asked for those cycles only.
  virtual bool draws(int cycle) const = 0;
  // The frame of a cycle it draws, once the observers have seen the cycle.
  virtual void add(const CycleRecord& cycle, const World& world, const FrameDrawing& drawing) = 0;
  // Moves what it wrote (run.mp4) into the run's staging directory.
  virtual void finish_into(const std::filesystem::path& dir) = 0;
  // What a person did to the obstacles since the last frame (a live window's drags), for the
  // simulator to schedule at the current time and to write into the run's config.ini as
  // [event.NAME] sections, so that the run can be repeated without anyone's hand.
  virtual std::vector<ObstacleEvent> take_events() { return {}; }
};

// What a sink is made from, once the simulator has set the run up.
struct FrameSinkContext {
  const Scenario& scenario;
  const hycar::maps::Environment& map;
  const std::vector<RangeSensorSpec>& sensors;
  const World& world;
};
using FrameSinkFactory = std::function<std::unique_ptr<FrameSink>(const FrameSinkContext&)>;

}  // namespace simrob3d
