#include "hycar/vital/steering_oscillation.h"

#include <cmath>

namespace hycar::vital {

void SteeringOscillation::add(double turn, double distance) {
  distance_ += std::abs(distance);
  const int side = turn > options_.dead_band ? 1 : turn < -options_.dead_band ? -1 : 0;
  if (side == 0)
    return;  // inside the band: the steering stays on the side it was last seen on
  if (side_ != 0 && side != side_)
    ++sign_changes_;
  side_ = side;
}

double SteeringOscillation::per_metre() const {
  return distance_ > 0 ? sign_changes_ / distance_ : 0.0;
}

}  // namespace hycar::vital
