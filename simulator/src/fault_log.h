#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "simrob3d/fault.h"

namespace simrob3d {

// A run's faults as it applied them, for faults.csv and metrics.json: each fault's window in
// cycles, and how many of its cycles the run reached (a mission may end before a fault does).
std::string fault_log_csv(const std::vector<FaultSpec>& faults, int cycles_run);
nlohmann::json fault_log_json(const std::vector<FaultSpec>& faults, int cycles_run);

}  // namespace simrob3d
