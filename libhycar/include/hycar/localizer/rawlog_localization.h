#pragma once

#include <cstdint>
#include <filesystem>
#include <ostream>
#include <string>

#include "hycar/localizer/localizer_options.h"
#include "hycar/localizer/rawlog_options.h"
#include "hycar/localizer/sonar_model_options.h"
#include "hycar/maps/maps_config.h"

namespace hycar::localizer {

// One `hycar localize` run: the localizer on a recorded MRPT rawlog instead of the simulator.
struct RawlogJob {
  std::filesystem::path rawlog;
  std::filesystem::path map;  // .dxf, .gridmap[.gz] or .simplemap[.gz]
  std::filesystem::path out_dir;
  std::string command;  // as typed, for the header of config.ini
  maps::MapsConfig maps;
  LocalizerOptions localizer;
  SonarModelOptions sonar_model;
  RawlogOptions rawlog_options;
  std::uint64_t seed = 1;
};

struct RawlogOutcome {
  std::size_t steps = 0;
  std::size_t localized_steps = 0;
  long first_localized_step = -1;  // -1: never
  int relocalizations = 0;
  bool map_mismatch = false;  // no reading matched the map in the first steps
  double total_s = 0;
};

// Reads the rawlog and the map (either failing with InputError before anything is written),
// runs the localizer over every step, and writes into out_dir, all or nothing:
// - trajectory_est.tum: per step "t x y z qx qy qz qw", t from the step's observation;
// - steps.csv: per step the estimate and the localizer's status;
// - config.ini: the effective configuration;
// - summary.json: counts, the share of steps localized, and the time each stage took.
// When no reading has matched the map after [rawlog] no_match_warning_steps steps (or by the end
// of a shorter log) one line goes to `warnings` and the run goes on. A progress bar over the
// steps shows on a terminal.
RawlogOutcome localize_rawlog(const RawlogJob& job, std::ostream& warnings);

}  // namespace hycar::localizer
