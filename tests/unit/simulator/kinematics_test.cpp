#include "simrob3d/kinematics.h"
#include "simrob3d/scenario.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "hycar/config/config_file.h"
#include "hycar/core/input_error.h"
#include "simrob3d/ackermann_kinematics.h"
#include "simrob3d/controller_api.h"
#include "simrob3d/differential_kinematics.h"

using simrob3d::AckermannKinematics;
using simrob3d::arc_length;
using simrob3d::arc_motion;
using simrob3d::DifferentialKinematics;
using simrob3d::Kinematics;
using simrob3d::KinematicsModel;
using simrob3d::KinematicsSpec;
using simrob3d::Motion;
using simrob3d::RobotOptions;

namespace {

struct Pose {
  double x = 0, y = 0, theta = 0;
};

// A motion is given in the robot frame at the start of the cycle.
Pose compose(const Pose& p, const Motion& m) {
  const double c = std::cos(p.theta), s = std::sin(p.theta);
  return {p.x + c * m.dx - s * m.dy, p.y + s * m.dx + c * m.dy, p.theta + m.dtheta};
}

KinematicsModel model_of(const std::string& name) {
  return name == "ackermann" ? KinematicsModel::Ackermann : KinematicsModel::Differential;
}

// No noise and an acceleration limit that never binds, so that geometry can be checked exactly.
KinematicsSpec exact_spec(const std::string& model) {
  KinematicsSpec spec;
  spec.model = model_of(model);
  spec.max_acceleration = 1000;
  spec.command_noise = 0;
  spec.slip = 0;
  spec.encoder_noise = 0;
  return spec;
}

struct Stats {
  double mean = 0, stddev = 0;
};

Stats stats(const std::vector<double>& values) {
  double sum = 0;
  for (double v : values)
    sum += v;
  const double mean = sum / values.size();
  double squares = 0;
  for (double v : values)
    squares += (v - mean) * (v - mean);
  return {mean, std::sqrt(squares / (values.size() - 1))};
}

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  const Stats sa = stats(a), sb = stats(b);
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    sum += (a[i] - sa.mean) * (b[i] - sb.mean);
  return sum / (a.size() - 1) / (sa.stddev * sb.stddev);
}

// The steering angle that bends a rear-axle arc, as the bicycle model relates them.
double steering_of(const Motion& m, double wheelbase) {
  return std::atan(m.dtheta * wheelbase / arc_length(m));
}

hycar::InputError rejection(const KinematicsSpec& spec) {
  try {
    Kinematics::create(spec);
  } catch (const hycar::InputError& e) {
    return e;
  }
  FAIL("the spec was accepted");
  throw std::logic_error("unreachable");
}

}  // namespace

TEST_CASE("Ackermann steering held constant drives a circle of radius L / tan(delta)",
          "[simulator][kinematics]") {
  const double wheelbase = GENERATE(0.06, 0.25, 1.5);
  const double steering = GENERATE(0.05, 0.3, 0.55, -0.4);
  const double speed = GENERATE(0.2, -0.2);
  CAPTURE(wheelbase, steering, speed);
  KinematicsSpec spec = exact_spec("ackermann");
  spec.wheelbase = wheelbase;
  spec.max_turn = 0.6;
  // The ramp from rest changes how fast the circle is driven, not which circle it is.
  spec.max_acceleration = 0.5;
  auto robot = Kinematics::create(spec);
  std::mt19937_64 rng(1);

  // Signed: the centre lies to the left of the start pose when positive.
  const double radius = wheelbase / std::tan(steering);
  const double tolerance = 1e-9 * std::max(1.0, std::abs(radius));
  Pose pose;
  int cycles = 0;
  double worst_centre = 0, worst_tangent = 0;
  while (std::abs(pose.theta) < 2.5 * std::numbers::pi && cycles < 1'000'000) {
    pose = compose(pose, robot->advance({speed, steering}, 0.05, rng));
    ++cycles;
    worst_centre =
        std::max(worst_centre, std::abs(std::hypot(pose.x, pose.y - radius) - std::abs(radius)));
    // On that circle the heading fixes the place: the pose must be its tangent there.
    worst_tangent = std::max({worst_tangent, std::abs(pose.x - radius * std::sin(pose.theta)),
                              std::abs(pose.y - radius * (1 - std::cos(pose.theta)))});
  }
  CHECK(std::abs(pose.theta) >= 2.5 * std::numbers::pi);  // more than a full turn, not a short arc
  CHECK(cycles >= 50);                                    // many poses on the circle, not a few
  CHECK(worst_centre <= tolerance);
  CHECK(worst_tangent <= tolerance);
  // Forward and backward the bicycle turns the same way round for the same steering.
  CHECK((pose.theta > 0) == (steering * speed > 0));
}

TEST_CASE("Differential odometry integrates a square back to its start without noise",
          "[simulator][kinematics]") {
  KinematicsSpec spec = exact_spec("differential");
  spec.wheelbase = 0.1;
  spec.max_speed = 0.5;
  spec.max_turn = 2.0;
  // Negligible, not zero: the encoders' decomposition into wheel increments and back must be
  // exact too, not only the shortcut taken for noise-free encoders.
  spec.encoder_noise = GENERATE(0.0, 1e-13);
  CAPTURE(spec.encoder_noise);
  auto robot = Kinematics::create(spec);
  std::mt19937_64 rng(7);
  const double dt = 0.1;

  Pose truth, odometry;
  std::vector<Pose> corners;
  for (int side = 0; side < 4; ++side) {
    for (int i = 0; i < 50; ++i) {  // 50 x 0.2 m/s x 0.1 s = 1 m
      const Motion m = robot->advance({0.2, 0.0}, dt, rng);
      truth = compose(truth, m);
      odometry = compose(odometry, robot->odometry(m, rng));
    }
    corners.push_back(odometry);
    for (int i = 0; i < 10; ++i) {  // 10 x pi/2 rad/s x 0.1 s = 90 degrees, on the spot
      const Motion m = robot->advance({0.0, std::numbers::pi / 2}, dt, rng);
      truth = compose(truth, m);
      odometry = compose(odometry, robot->odometry(m, rng));
    }
  }
  const std::vector<Pose> expected = {{1, 0, 0},
                                      {1, 1, std::numbers::pi / 2},
                                      {0, 1, std::numbers::pi},
                                      {0, 0, 1.5 * std::numbers::pi}};
  for (std::size_t i = 0; i < 4; ++i) {
    CAPTURE(i);
    CHECK(std::abs(corners[i].x - expected[i].x) <= 1e-9);
    CHECK(std::abs(corners[i].y - expected[i].y) <= 1e-9);
    CHECK(std::abs(corners[i].theta - expected[i].theta) <= 1e-9);
  }
  for (const Pose& p : {truth, odometry}) {
    CHECK(std::abs(p.x) <= 1e-9);
    CHECK(std::abs(p.y) <= 1e-9);
    CHECK(std::abs(p.theta - 2 * std::numbers::pi) <= 1e-9);
  }
}

TEST_CASE("Arc motions go straight, turn on the spot and invert exactly",
          "[simulator][kinematics]") {
  const Motion straight = arc_motion(0.3, 0);
  CHECK(straight.dx == 0.3);
  CHECK(straight.dy == 0);
  const Motion spin = arc_motion(0, -1.2);
  CHECK(spin.dx == 0);
  CHECK(spin.dy == 0);
  CHECK(spin.dtheta == -1.2);
  // A quarter circle of radius 2 to the left ends 2 ahead and 2 to the left.
  const Motion quarter = arc_motion(std::numbers::pi, std::numbers::pi / 2);
  CHECK(quarter.dx == Approx(2).epsilon(1e-14));
  CHECK(quarter.dy == Approx(2).epsilon(1e-14));
  // Tiny turns must not lose the sideways drift to cancellation.
  const Motion nudge = arc_motion(1.0, 1e-9);
  CHECK(nudge.dy == Approx(0.5e-9).epsilon(1e-12));
  for (double distance : {-0.4, 0.01, 2.0}) {
    for (double turn : {-3.0, -1e-10, 0.0, 0.7, 6.0}) {
      CAPTURE(distance, turn);
      CHECK(arc_length(arc_motion(distance, turn)) == Approx(distance).epsilon(1e-12));
    }
  }
}

TEST_CASE("Commands beyond the maximum speed and turn are clipped", "[simulator][kinematics]") {
  const double dt = 0.1;
  std::mt19937_64 rng(3);
  SECTION("ackermann") {
    KinematicsSpec spec = exact_spec("ackermann");
    spec.max_speed = 0.2;
    spec.max_turn = 0.5;
    AckermannKinematics robot(spec);
    Motion m = robot.advance({5.0, 3.0}, dt, rng);
    CHECK(robot.speed() == 0.2);
    CHECK(robot.steering() == 0.5);
    CHECK(arc_length(m) == Approx(0.2 * dt).epsilon(1e-12));
    CHECK(m.dtheta == Approx(0.2 * dt * std::tan(0.5) / spec.wheelbase).epsilon(1e-12));
    m = robot.advance({-5.0, -3.0}, dt, rng);
    CHECK(robot.speed() == -0.2);
    CHECK(robot.steering() == -0.5);
    CHECK(arc_length(m) == Approx(-0.2 * dt).epsilon(1e-12));
  }
  SECTION("differential") {
    KinematicsSpec spec = exact_spec("differential");
    spec.max_speed = 0.2;
    spec.max_turn = 0.6;
    auto robot = Kinematics::create(spec);
    Motion m = robot->advance({5.0, 3.0}, dt, rng);
    CHECK(robot->speed() == 0.2);
    CHECK(m.dtheta == Approx(0.6 * dt).epsilon(1e-12));
    m = robot->advance({-5.0, -3.0}, dt, rng);
    CHECK(robot->speed() == -0.2);
    CHECK(m.dtheta == Approx(-0.6 * dt).epsilon(1e-12));
  }
  SECTION("command noise does not lift the steering past its stop") {
    KinematicsSpec spec = exact_spec("ackermann");
    spec.max_turn = 0.5;
    spec.command_noise = 0.2;
    AckermannKinematics robot(spec);
    double widest = 0;
    for (int i = 0; i < 1000; ++i) {
      robot.advance({0.1, 0.5}, dt, rng);
      widest = std::max(widest, std::abs(robot.steering()));
    }
    CHECK(widest <= 0.5);
  }
}

TEST_CASE("Speed changes by at most max_acceleration times the cycle time",
          "[simulator][kinematics]") {
  const std::string model = GENERATE("ackermann", "differential");
  CAPTURE(model);
  KinematicsSpec spec = exact_spec(model);
  spec.max_speed = 0.2;
  spec.max_acceleration = 1.0;
  const double dt = 0.05;  // at most 0.05 m/s per cycle
  std::mt19937_64 rng(11);

  SECTION("from rest, without noise") {
    auto robot = Kinematics::create(spec);
    const Motion first = robot->advance({0.2, 0.0}, dt, rng);
    CHECK(robot->speed() == Approx(0.05).epsilon(1e-12));
    CHECK(first.dx == Approx(0.05 * dt).epsilon(1e-12));
    for (int i = 0; i < 3; ++i)
      robot->advance({0.2, 0.0}, dt, rng);
    CHECK(robot->speed() == Approx(0.2).epsilon(1e-12));
    // Reversing takes the ramp down and up again: 8 cycles from +0.2 to -0.2.
    std::vector<double> speeds;
    for (int i = 0; i < 9; ++i) {
      robot->advance({-0.2, 0.0}, dt, rng);
      speeds.push_back(robot->speed());
    }
    CHECK(speeds[3] == Approx(0.0).margin(1e-12));
    CHECK(speeds[6] > -0.2 + 1e-6);
    CHECK(speeds[7] == Approx(-0.2).epsilon(1e-12));
    CHECK(speeds[8] == Approx(-0.2).epsilon(1e-12));
  }
  SECTION("from rest, with command noise") {
    spec.command_noise = 0.05;
    double fastest = 0;
    for (int run = 0; run < 200; ++run) {
      auto robot = Kinematics::create(spec);
      robot->advance({0.2, 0.1}, dt, rng);
      fastest = std::max(fastest, robot->speed());
    }
    CHECK(fastest <= 1.0 * dt);
  }
}

TEST_CASE("Command noise of 1 % spreads the executed command by 1 % around it",
          "[simulator][kinematics]") {
  const std::string model = GENERATE("ackermann", "differential");
  CAPTURE(model);
  KinematicsSpec spec = exact_spec(model);
  spec.command_noise = 0.01;
  spec.max_turn = 1.0;
  auto robot = Kinematics::create(spec);
  std::mt19937_64 rng(20260101);
  const double dt = 0.05, speed = 0.1, turn = 0.3;
  const int n = 20000;

  std::vector<double> speeds, turns;
  double worst_distance = 0;
  for (int i = 0; i < n; ++i) {
    const Motion m = robot->advance({speed, turn}, dt, rng);
    speeds.push_back(robot->speed());
    worst_distance = std::max(worst_distance, std::abs(arc_length(m) - robot->speed() * dt));
    turns.push_back(model == "ackermann" ? steering_of(m, spec.wheelbase) : m.dtheta / dt);
  }
  CHECK(worst_distance < 1e-12);  // the robot drives at the speed it reports
  // Standard errors: 1 % / sqrt(n) = 7e-5 of the mean, and 0.5 % of the spread. The bounds are
  // five and twenty of them: loose enough for any seed, tight enough to catch a wrong sigma.
  const Stats v = stats(speeds), t = stats(turns);
  CHECK(std::abs(v.mean / speed - 1) < 3.5e-4);
  CHECK(std::abs(t.mean / turn - 1) < 3.5e-4);
  CHECK(v.stddev / speed == Approx(0.01).epsilon(0.1));
  CHECK(t.stddev / turn == Approx(0.01).epsilon(0.1));
  // Speed and turn are perturbed independently.
  CHECK(std::abs(correlation(speeds, turns)) < 0.05);
}

TEST_CASE("Slip changes the distance driven but not the curvature", "[simulator][kinematics]") {
  KinematicsSpec spec = exact_spec("differential");
  spec.slip = 0.05;
  spec.max_turn = 1.0;
  auto robot = Kinematics::create(spec);
  std::mt19937_64 rng(5);
  const double dt = 0.1;
  robot->advance({0.1, 0.5}, dt, rng);  // past the ramp
  std::vector<double> shares;
  double worst_curvature = 0;
  for (int i = 0; i < 20000; ++i) {
    const Motion m = robot->advance({0.1, 0.5}, dt, rng);
    const double distance = arc_length(m);
    shares.push_back(distance / (0.1 * dt));
    worst_curvature = std::max(worst_curvature, std::abs(m.dtheta / distance - 5.0));
  }
  CHECK(worst_curvature < 1e-9);  // 0.5 rad/s at 0.1 m/s
  const Stats s = stats(shares);
  CHECK(std::abs(s.mean - 1) < 5 * 0.05 / std::sqrt(20000.0));
  CHECK(s.stddev == Approx(0.05).epsilon(0.1));
}

TEST_CASE("Encoder noise of 10 % spreads odometry around the true motion",
          "[simulator][kinematics]") {
  std::mt19937_64 rng(99);
  const int n = 20000;
  // Standard errors of the spreads below are 1 / sqrt(2 n) = 0.5 % of them; the bounds are 10 %.
  SECTION("differential: one encoder per wheel") {
    KinematicsSpec spec = exact_spec("differential");
    spec.encoder_noise = 0.10;
    spec.wheelbase = 0.1;
    auto robot = Kinematics::create(spec);
    const Motion truth = arc_motion(0.01, 0.0);  // straight: both wheels roll 1 cm
    std::vector<double> distances, turns;
    int differing = 0;
    for (int i = 0; i < n; ++i) {
      const Motion odo = robot->odometry(truth, rng);
      distances.push_back(arc_length(odo) / 0.01);
      turns.push_back(odo.dtheta);
      differing += odo.dx != truth.dx || odo.dtheta != truth.dtheta;
    }
    CHECK(differing == n);
    const Stats d = stats(distances), t = stats(turns);
    // The mean of two wheels: sigma / sqrt 2. Their difference over the separation turns.
    CHECK(std::abs(d.mean - 1) < 5 * 0.0707 / std::sqrt(n));
    CHECK(d.stddev == Approx(0.10 / std::sqrt(2)).epsilon(0.1));
    const double turn_sigma = 0.01 * 0.10 * std::sqrt(2) / 0.1;
    CHECK(std::abs(t.mean) < 5 * turn_sigma / std::sqrt(n));
    CHECK(t.stddev == Approx(turn_sigma).epsilon(0.1));
  }
  SECTION("ackermann: a rear distance encoder and a steering sensor") {
    KinematicsSpec spec = exact_spec("ackermann");
    spec.encoder_noise = 0.10;
    AckermannKinematics robot(spec);
    robot.advance({0.1, 0.3}, 0.1, rng);
    const Motion truth = robot.advance({0.1, 0.3}, 0.1, rng);
    REQUIRE(steering_of(truth, spec.wheelbase) == Approx(0.3).epsilon(1e-12));
    std::vector<double> distances, steerings;
    for (int i = 0; i < n; ++i) {
      const Motion odo = robot.odometry(truth, rng);
      distances.push_back(arc_length(odo) / 0.01);
      steerings.push_back(steering_of(odo, spec.wheelbase) / 0.3);
    }
    const Stats d = stats(distances), s = stats(steerings);
    CHECK(std::abs(d.mean - 1) < 5 * 0.1 / std::sqrt(n));
    CHECK(d.stddev == Approx(0.10).epsilon(0.1));
    CHECK(std::abs(s.mean - 1) < 5 * 0.1 / std::sqrt(n));
    CHECK(s.stddev == Approx(0.10).epsilon(0.1));
    CHECK(std::abs(correlation(distances, steerings)) < 0.05);
  }
}

TEST_CASE("The same seed gives the same motions and odometry", "[simulator][kinematics]") {
  const std::string model = GENERATE("ackermann", "differential");
  CAPTURE(model);
  KinematicsSpec spec;
  spec.model = model_of(model);
  spec.slip = 0.02;
  auto run = [&spec](std::uint64_t seed) {
    auto robot = Kinematics::create(spec);
    std::mt19937_64 rng(seed);
    std::vector<double> out;
    for (int i = 0; i < 2000; ++i) {
      const SR3_Command command{0.25 * std::sin(i * 0.01), 0.7 * std::cos(i * 0.013)};
      const Motion m = robot->advance(command, 0.05, rng);
      const Motion odo = robot->odometry(m, rng);
      out.insert(out.end(), {m.dx, m.dy, m.dtheta, odo.dx, odo.dy, odo.dtheta, robot->speed()});
    }
    return out;
  };
  const auto first = run(42);
  CHECK(run(42) == first);  // bit for bit
  CHECK(run(43) != first);
}

TEST_CASE("Commands and cycle times that are not finite numbers are refused",
          "[simulator][kinematics]") {
  auto robot = Kinematics::create(KinematicsSpec{});
  std::mt19937_64 rng(1);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(robot->advance({nan, 0.0}, 0.05, rng), std::invalid_argument);
  CHECK_THROWS_AS(robot->advance({0.1, nan}, 0.05, rng), std::invalid_argument);
  CHECK_THROWS_AS(robot->advance({0.1, 0.0}, 0.0, rng), std::invalid_argument);
  CHECK_THROWS_AS(robot->advance({0.1, 0.0}, -0.05, rng), std::invalid_argument);
}

TEST_CASE("Non-physical kinematics specs are refused, naming the key", "[simulator][kinematics]") {
  struct Case {
    std::string key;
    std::function<void(KinematicsSpec&)> spoil;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<Case> cases = {
      {"wheelbase", [](auto& s) { s.wheelbase = 0; }},
      {"wheelbase", [](auto& s) { s.wheelbase = -0.06; }},
      {"wheelbase", [nan](auto& s) { s.wheelbase = nan; }},
      {"max_speed", [](auto& s) { s.max_speed = 0; }},
      {"max_speed", [inf](auto& s) { s.max_speed = inf; }},
      {"max_acceleration", [](auto& s) { s.max_acceleration = -1; }},
      {"max_turn", [](auto& s) { s.max_turn = 0; }},
      {"max_turn", [](auto& s) { s.max_turn = std::numbers::pi / 2; }},
      {"max_turn", [](auto& s) { s.max_turn = 2.0; }},
      {"max_turn",
       [](auto& s) {
         s.model = KinematicsModel::Differential;
         s.max_turn = -1;
       }},
      {"command_noise", [](auto& s) { s.command_noise = -0.01; }},
      {"slip", [](auto& s) { s.slip = -0.1; }},
      {"encoder_noise", [](auto& s) { s.encoder_noise = -0.1; }},
      {"encoder_noise", [nan](auto& s) { s.encoder_noise = nan; }},
  };
  SECTION("each bad value names its key") {
    for (const Case& c : cases) {
      KinematicsSpec spec;
      c.spoil(spec);
      CAPTURE(c.key, spec.model, spec.max_turn);
      const hycar::InputError e = rejection(spec);
      CHECK(e.where().section == "robot");
      CHECK(e.where().key == c.key);
      CHECK_THAT(e.what(), Catch::Contains("[robot] " + c.key));
    }
  }

  SECTION("an unknown model is refused where it is read, listing the known ones") {
    try {
      (void)RobotOptions::schema().load(
          hycar::config::ConfigFile::from_text("[robot]\nkinematics = tricycle\n"));
      FAIL("no error");
    } catch (const hycar::InputError& e) {
      CHECK(e.where().key == "kinematics");
      CHECK_THAT(e.what(), Catch::Contains("tricycle") && Catch::Contains("ackermann") &&
                               Catch::Contains("differential"));
    }
  }
  SECTION("limits that are physical pass") {
    KinematicsSpec spec;
    spec.command_noise = spec.slip = spec.encoder_noise = 0;
    CHECK_NOTHROW(Kinematics::create(spec));
    spec.model = KinematicsModel::Differential;
    spec.max_turn = 6.0;  // rad/s: no steering geometry to bound it
    CHECK_NOTHROW(Kinematics::create(spec));
  }
}
