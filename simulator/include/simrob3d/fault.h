#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "hycar/config/config_file.h"
#include "hycar/config/section_schema.h"
#include "simrob3d/range_sensor.h"

namespace simrob3d {

// What goes wrong: a sensor's readings (dead, stuck, spikes, delayed frames), the encoders
// (dropout), the wheels' grip (slip, spinning) or the robot's place (kidnap).
enum class FaultType {
  DeadSonar,       // the sensor reads its max range
  StuckSonar,      // the sensor reads `value` m
  Spikes,          // each reading is, with `probability`, a uniform draw over the sensor's range
  EncoderDropout,  // the odometry reports no motion
  Slip,            // the robot makes `factor` of the motion the encoders count
  Spinning,        // the wheels turn and the encoders count, but the robot does not move
  Kidnap,          // at the onset the robot is carried to (x, y, theta_deg)
  DelayedFrames    // the readings reach the controller `delay_cycles` cycles late
};

const char* to_string(FaultType type);
// Whether the type acts on sensors (and so reads `sensor`).
bool reads_sensors(FaultType type);

// [fault.NAME], as written in the file.
struct FaultOptions {
  FaultType type = FaultType::DeadSonar;
  double start_s = 0;
  double duration_s = 0;
  std::string sensor = "";  // a sensor id (the rN column of cycles.csv) or "all"
  double value = 0;
  double probability = 0;
  double factor = 0.5;
  int delay_cycles = 0;
  double x = 0, y = 0, theta_deg = 0;
  static const hycar::config::SectionSchema<FaultOptions>& schema();
};

// One fault as a run applies it: active over the cycles [onset, end). Cycles, not seconds, so
// that the simulator and whatever scores the run agree on its window to the cycle.
struct FaultSpec {
  std::string name;
  FaultOptions options;
  std::optional<int> sensor;  // empty: every sensor (or none, for a type that reads none)
  int onset = 0;
  int end = 0;

  bool active(int cycle) const { return cycle >= onset && cycle < end; }
  bool targets(int sensor_id) const { return !sensor || *sensor == sensor_id; }
};

// Every [fault.NAME] section of `file`, checked against the run's sensors and cycle time.
// InputError naming the section and key for a bad value, or a key that the type does not read.
std::vector<FaultSpec> faults_from_file(const hycar::config::ConfigFile& file,
                                        const std::vector<RangeSensorSpec>& sensors,
                                        double cycle_time);
void write_faults(std::ostream& out, const std::vector<FaultSpec>& faults);

}  // namespace simrob3d
