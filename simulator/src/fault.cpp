#include "simrob3d/fault.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>

namespace simrob3d {
namespace {

using hycar::config::Range;
using hycar::config::SectionSchema;

constexpr const char* kPrefix = "fault.";

// The keys each type reads beyond type, start_s and duration_s; any other key in its section
// would be silently ignored, so it is refused.
const std::map<FaultType, std::set<std::string>>& own_keys() {
  static const std::map<FaultType, std::set<std::string>> keys{
      {FaultType::DeadSonar, {"sensor"}},
      {FaultType::StuckSonar, {"sensor", "value"}},
      {FaultType::Spikes, {"sensor", "probability"}},
      {FaultType::EncoderDropout, {}},
      {FaultType::Slip, {"factor"}},
      {FaultType::Spinning, {}},
      {FaultType::Kidnap, {"x", "y", "theta_deg"}},
      {FaultType::DelayedFrames, {"sensor", "delay_cycles"}}};
  return keys;
}

bool read_by(FaultType type, const std::string& key) {
  return key == "type" || key == "start_s" || key == "duration_s" || own_keys().at(type).count(key);
}

void check_keys_of_type(const hycar::config::ConfigFile& file, const std::string& section,
                        FaultType type) {
  const auto& own = own_keys().at(type);
  for (const auto& key : file.keys(section)) {
    if (read_by(type, key))
      continue;
    file.fail(section, key, std::string("type = ") + to_string(type) + " does not read this key");
  }
  for (const char* required : {"sensor", "value", "probability", "delay_cycles", "x", "y"}) {
    if (own.count(required) && !file.value(section, required))
      file.fail(section, required, std::string("type = ") + to_string(type) + " needs this key");
  }
}

// "all", or the id of one of the run's sensors.
std::optional<int> target_sensor(const hycar::config::ConfigFile& file, const std::string& section,
                                 const std::string& text,
                                 const std::vector<RangeSensorSpec>& sensors) {
  if (text == "all")
    return std::nullopt;
  const int count = static_cast<int>(sensors.size());
  std::size_t used = 0;
  int id = -1;
  try {
    id = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || id < 0 || id >= count) {
    file.fail(section, "sensor",
              "'" + text + "' is not 'all' or a sensor id 0.." + std::to_string(count - 1));
  }
  return id;
}

void check_values(const hycar::config::ConfigFile& file, const std::string& section,
                  const FaultSpec& f, const std::vector<RangeSensorSpec>& sensors) {
  const FaultOptions& o = f.options;
  if (o.type == FaultType::StuckSonar) {
    for (const auto& s : sensors) {
      if (f.targets(s.id) && !(o.value >= s.min_range && o.value <= s.max_range))
        file.fail(section, "value",
                  "must lie within sensor " + std::to_string(s.id) + "'s range (" +
                      hycar::config::detail::format_double(s.min_range) + ".." +
                      hycar::config::detail::format_double(s.max_range) + " m)");
    }
  }
  if (o.type == FaultType::Kidnap && o.duration_s != 0)
    file.fail(section, "duration_s", "a kidnap happens at its start_s: leave duration_s at 0");
  if (o.type != FaultType::Kidnap && !(o.duration_s > 0))
    file.fail(section, "duration_s", "must be above 0 s");
}

}  // namespace

const char* to_string(FaultType type) {
  switch (type) {
    case FaultType::DeadSonar:
      return "dead_sonar";
    case FaultType::StuckSonar:
      return "stuck_sonar";
    case FaultType::Spikes:
      return "spikes";
    case FaultType::EncoderDropout:
      return "encoder_dropout";
    case FaultType::Slip:
      return "slip";
    case FaultType::Spinning:
      return "spinning";
    case FaultType::Kidnap:
      return "kidnap";
    case FaultType::DelayedFrames:
      return "delayed_frames";
  }
  return "?";
}

bool reads_sensors(FaultType type) {
  return own_keys().at(type).count("sensor") > 0;
}

const SectionSchema<FaultOptions>& FaultOptions::schema() {
  static const SectionSchema<FaultOptions> s{
      "fault",
      "A fault injected into a run: [fault.NAME]",
      {{"type",
        hycar::config::enum_member<&FaultOptions::type>(),
        "",
        {},
        "dead_sonar: the sensor reads max range; stuck_sonar: it reads value; spikes: each "
        "reading is, with probability, a uniform draw over the sensor's range; encoder_dropout: "
        "the odometry reports no motion; slip: the robot makes factor of the motion the encoders "
        "count; spinning: the encoders count, the robot does not move; kidnap: at start_s the "
        "robot is carried to x, y, theta_deg; delayed_frames: the readings reach the controller "
        "delay_cycles cycles late",
        {"dead_sonar", "stuck_sonar", "spikes", "encoder_dropout", "slip", "spinning", "kidnap",
         "delayed_frames"}},
       {"start_s", &FaultOptions::start_s, "s", Range::at_least(0), "when it begins"},
       {"duration_s", &FaultOptions::duration_s, "s", Range::at_least(0),
        "how long it lasts (kidnap: 0)"},
       {"sensor",
        &FaultOptions::sensor,
        "",
        {},
        "dead_sonar, stuck_sonar, spikes, delayed_frames: the sensor id (the rN column of "
        "cycles.csv) or all"},
       {"value", &FaultOptions::value, "m", Range::at_least(0), "stuck_sonar: the range it reads"},
       {"probability", &FaultOptions::probability, "", Range::between(0, 1),
        "spikes: the chance of each reading to be a spike"},
       {"factor", &FaultOptions::factor, "", Range::between(0, 1),
        "slip: the share of the counted motion the robot makes (0: none)"},
       {"delay_cycles", &FaultOptions::delay_cycles, "cycles", Range::between(1, 1000),
        "delayed_frames: how late the readings arrive"},
       {"x", &FaultOptions::x, "m", {}, "kidnap: where the robot is carried, x"},
       {"y", &FaultOptions::y, "m", {}, "kidnap: y"},
       {"theta_deg", &FaultOptions::theta_deg, "deg", {}, "kidnap: heading"}}};
  return s;
}

std::vector<FaultSpec> faults_from_file(const hycar::config::ConfigFile& file,
                                        const std::vector<RangeSensorSpec>& sensors,
                                        double cycle_time) {
  std::vector<FaultSpec> faults;
  for (const auto& section : file.sections()) {
    if (section.rfind(kPrefix, 0) != 0)
      continue;
    FaultSpec f;
    f.name = section.substr(std::string(kPrefix).size());
    f.options = FaultOptions::schema().load(file, section);
    check_keys_of_type(file, section, f.options.type);
    if (reads_sensors(f.options.type))
      f.sensor = target_sensor(file, section, f.options.sensor, sensors);
    check_values(file, section, f, sensors);
    // Cycle k runs at k * cycle_time: the fault covers the cycles whose time lies in
    // [start_s, start_s + duration_s); a kidnap is one cycle's event.
    // A time past 2^31 cycles is clamped there (fuzz_ini found 2e17 cycles, undefined as an
    // int): no run lasts that long, so the fault keeps its meaning.
    const auto cycle_at = [&](double t) {
      constexpr double kLast = std::numeric_limits<int>::max() - 1;
      return static_cast<int>(std::clamp(std::ceil(t / cycle_time - 1e-9), -kLast, kLast));
    };
    f.onset = cycle_at(f.options.start_s);
    f.end = f.options.type == FaultType::Kidnap
                ? f.onset + 1
                : cycle_at(f.options.start_s + f.options.duration_s);
    faults.push_back(f);
  }
  return faults;
}

void write_faults(std::ostream& out, const std::vector<FaultSpec>& faults) {
  for (const auto& f : faults) {
    // The schema writes every key as a comment line and a key line; the keys the type does
    // not read are left out, since loading refuses them.
    std::ostringstream section;
    FaultOptions::schema().write(section, f.options, kPrefix + f.name);
    std::istringstream lines(section.str());
    std::string header, comment, line;
    std::getline(lines, header);
    out << "\n" << header << "\n";
    while (std::getline(lines, comment) && std::getline(lines, line)) {
      if (read_by(f.options.type, line.substr(0, line.find(' '))))
        out << comment << "\n" << line << "\n";
    }
  }
}

}  // namespace simrob3d
