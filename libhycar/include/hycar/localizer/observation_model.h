#pragma once

#include <mrpt/math/TPose2D.h>

#include <cmath>
#include <functional>
#include <memory>
#include <vector>

#include "hycar/localizer/range_oracle.h"
#include "hycar/localizer/range_sensor_mount.h"
#include "hycar/localizer/sonar_model.h"

namespace hycar::localizer {

// The robot's range sensors as the particle filter scores them: per mount its pose, a beam model
// and an oracle of expected ranges. Mounts of one kind (same aperture and range limits) share
// one oracle and one model, so sixteen sonars cost one table.
class ObservationModel {
 public:
  // Builds the oracle for one kind of sensor; called once per kind.
  using OracleFactory = std::function<std::shared_ptr<const RangeOracle>(
      double aperture, double min_range, double max_range)>;

  // Throws InputError ([sonar_model]) for bad model options and std::invalid_argument for a
  // mount with bad limits or a duplicate id.
  ObservationModel(std::vector<RangeSensorMount> mounts, const SonarModelOptions& options,
                   const OracleFactory& factory);

  const std::vector<RangeSensorMount>& mounts() const { return mounts_; }
  // Index of the mount with that id, -1 when there is none.
  int mount_index(int sensor_id) const;
  const SonarModel& model(int mount) const { return *kinds_[kind_of_[mount]].model; }
  const RangeOracle& oracle(int mount) const { return *kinds_[kind_of_[mount]].oracle; }
  int kinds() const { return static_cast<int>(kinds_.size()); }
  // Memory the oracles keep, all kinds together.
  std::size_t table_bytes() const;

  // What mount `mount` should read with the robot at `robot`.
  double expected(int mount, const mrpt::math::TPose2D& robot) const {
    const RangeSensorMount& s = mounts_[mount];
    const double c = std::cos(robot.phi), sn = std::sin(robot.phi);
    return oracle(mount).expected(robot.x + c * s.x - sn * s.y, robot.y + sn * s.x + c * s.y,
                                  robot.phi + s.theta);
  }

 private:
  struct Kind {
    std::shared_ptr<const RangeOracle> oracle;
    std::shared_ptr<const SonarModel> model;
  };
  std::vector<RangeSensorMount> mounts_;
  std::vector<int> kind_of_;
  std::vector<Kind> kinds_;
};

}  // namespace hycar::localizer
