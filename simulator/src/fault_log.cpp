#include "fault_log.h"

#include <algorithm>
#include <sstream>

namespace simrob3d {
namespace {

int applied_cycles(const FaultSpec& f, int cycles_run) {
  return std::max(0, std::min(f.end, cycles_run) - f.onset);
}

// A sensor id, "all", or "" for a fault that acts on no sensor.
std::string target(const FaultSpec& f) {
  if (!reads_sensors(f.options.type))
    return "";
  return f.sensor ? std::to_string(*f.sensor) : "all";
}

}  // namespace

std::string fault_log_csv(const std::vector<FaultSpec>& faults, int cycles_run) {
  std::ostringstream out;
  out << "name,type,sensor,start_s,duration_s,onset_cycle,end_cycle,applied_cycles\n";
  for (const auto& f : faults) {
    out << f.name << "," << to_string(f.options.type) << "," << target(f) << ","
        << f.options.start_s << "," << f.options.duration_s << "," << f.onset << "," << f.end << ","
        << applied_cycles(f, cycles_run) << "\n";
  }
  return out.str();
}

nlohmann::json fault_log_json(const std::vector<FaultSpec>& faults, int cycles_run) {
  nlohmann::json log = nlohmann::json::array();
  for (const auto& f : faults) {
    log.push_back({{"name", f.name},
                   {"type", to_string(f.options.type)},
                   {"sensor", target(f)},
                   {"onset_cycle", f.onset},
                   {"end_cycle", f.end},
                   {"applied_cycles", applied_cycles(f, cycles_run)}});
  }
  return log;
}

}  // namespace simrob3d
