#include "hycar/localizer/observation_model.h"

#include <stdexcept>
#include <string>

namespace hycar::localizer {

ObservationModel::ObservationModel(std::vector<RangeSensorMount> mounts,
                                   const SonarModelOptions& options, const OracleFactory& factory)
    : mounts_(std::move(mounts)) {
  options.validate();
  std::vector<RangeSensorMount> representatives;  // one mount per kind
  for (std::size_t i = 0; i < mounts_.size(); ++i) {
    const RangeSensorMount& m = mounts_[i];
    for (std::size_t j = 0; j < i; ++j) {
      if (mounts_[j].id == m.id)
        throw std::invalid_argument("range sensors: id " + std::to_string(m.id) + " used twice");
    }
    int kind = -1;
    for (std::size_t k = 0; k < representatives.size(); ++k) {
      if (same_kind(representatives[k], m))
        kind = static_cast<int>(k);
    }
    if (kind < 0) {
      kind = static_cast<int>(kinds_.size());
      representatives.push_back(m);
      kinds_.push_back({factory(m.aperture, m.min_range, m.max_range),
                        std::make_shared<const SonarModel>(options, m.min_range, m.max_range)});
    }
    kind_of_.push_back(kind);
  }
}

int ObservationModel::mount_index(int sensor_id) const {
  for (std::size_t i = 0; i < mounts_.size(); ++i) {
    if (mounts_[i].id == sensor_id)
      return static_cast<int>(i);
  }
  return -1;
}

std::size_t ObservationModel::table_bytes() const {
  std::size_t sum = 0;
  for (const Kind& k : kinds_)
    sum += k.oracle->bytes();
  return sum;
}

}  // namespace hycar::localizer
