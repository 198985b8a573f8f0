#pragma once

namespace hycar::vital {

// How much a controller weaves: sign changes of the steering command per metre driven (the
// experiments' `nav_oscillation`). A command inside ±`dead_band` of zero is driving straight and
// carries no sign, so that dithering around zero is not counted; a change is a swing from beyond
// one edge of the band to beyond the other, however many cycles it takes. The band is in the
// command's unit (rad of steering, or rad/s of turn rate for a differential robot). Only the
// distance driven normalises the count, so that a robot that crawls is not flattered.
class SteeringOscillation {
 public:
  struct Options {
    // 0.05 rad of steering on the paper's robot (6 cm wheelbase) is a turn radius of 1.2 m, well
    // beyond any room it drives in: straight for practical purposes. The cost: a weave whose
    // amplitude stays inside the band is not seen at all.
    double dead_band = 0.05;
  };

  explicit SteeringOscillation(const Options& options) : options_(options) {}

  // One cycle: the turn commanded and the distance driven under it (its sign is ignored).
  void add(double turn, double distance);

  int sign_changes() const { return sign_changes_; }
  double distance() const { return distance_; }
  // Sign changes per metre; 0 before the robot has moved.
  double per_metre() const;

 private:
  Options options_;
  int side_ = 0;  // -1, 0 (not yet out of the band) or +1: where the steering last was
  int sign_changes_ = 0;
  double distance_ = 0;
};

}  // namespace hycar::vital
