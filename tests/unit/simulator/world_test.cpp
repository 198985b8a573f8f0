#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <set>

#include "hycar/core/input_error.h"
#include "simrob3d/range_sensor.h"
#include "simrob3d/world.h"

using namespace simrob3d;
using Catch::Matchers::Contains;

namespace {

// A closed 4 x 4 m room: a frame ring outside and the free-space ring inside, so that the band
// between them is solid.
void add_room(World& w, double size = 4.0) {
  w.add_walls({{{-1, -1}, {size + 1, -1}, {size + 1, size + 1}, {-1, size + 1}},
               {{0, 0}, {size, 0}, {size, size}, {0, size}}});
}

ObstacleSpec square(const std::string& name, double x, double y, double side) {
  ObstacleSpec box;
  box.name = name;
  box.x = x;
  box.y = y;
  box.length = side;
  box.width = side;
  return box;
}

// A 6 cm cart going along y = 2 from cart_x to cart_to, once, and the paper's robot at
// (robot_x, 2) facing east, driving on at robot_speed (m/s) in a 4 m room.
struct CartMeeting {
  double cart_x, cart_to, cart_speed, robot_x, robot_speed;
};

// Their first contact, within 8 s; the test fails without one.
Collision first_cart_contact(const CartMeeting& m) {
  World w;
  add_room(w);
  ObstacleSpec cart = square("cart", m.cart_x, 2.0, 0.06);
  cart.waypoints = {{m.cart_to, 2.0}};
  cart.speed = m.cart_speed;
  cart.cyclic = false;
  w.add_obstacle(cart);
  w.place_robot(0.08, 0.06, {m.robot_x, 2.0, 0.0});
  for (int i = 0; i < 80 && w.collisions().empty(); ++i)
    w.step({m.robot_speed * 0.1, 0.0, 0.0}, 0.1);
  REQUIRE(!w.collisions().empty());
  return w.collisions().front();
}

RangeSensorSpec forward_sensor(SR3_SensorKind kind, double aperture, double noise = 0.0) {
  RangeSensorSpec s;
  s.kind = kind;
  s.aperture = aperture;
  s.min_range = 0.01;
  s.max_range = 1.0;
  s.noise = noise;
  return s;
}

double read_once(const World& w, const mrpt::math::TPose2D& pose, const RangeSensorSpec& s,
                 std::uint64_t seed = 1) {
  std::mt19937_64 rng(seed);
  std::vector<SR3_Reading> out;
  read_sensor(w, pose, s, rng, out);
  REQUIRE(out.size() == 1);
  return out.front().range;
}

}  // namespace

TEST_CASE("a sonar facing a wall reads its distance within the noise", "[simulator][sensors]") {
  World w;
  add_room(w);
  const auto sonar = forward_sensor(SR3_SONAR, 30 * std::numbers::pi / 180, 0.05);
  const mrpt::math::TPose2D pose{3.5, 2.0, 0.0};  // 0.5 m from the east wall
  double sum = 0, sum2 = 0;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    const double r = read_once(w, pose, sonar, static_cast<std::uint64_t>(i));
    sum += r;
    sum2 += r * r;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  CHECK(mean == Approx(0.5).margin(0.003));
  CHECK(sd == Approx(0.025).epsilon(0.1));  // 5 % of 0.5 m
  // Noise-free, the cone's nearest echo is the perpendicular distance.
  CHECK(read_once(w, pose, forward_sensor(SR3_SONAR, 30 * std::numbers::pi / 180)) == Approx(0.5));
  // Nothing within range: max range.
  CHECK(read_once(w, {2.0, 2.0, 0.0}, forward_sensor(SR3_SONAR, 30 * std::numbers::pi / 180)) ==
        1.0);
}

TEST_CASE("the sonar cone sees an off-axis post that a narrow beam misses",
          "[simulator][sensors]") {
  World w;
  add_room(w);
  ObstacleSpec post;
  post.name = "post";
  post.shape = simrob3d::ObstacleShape::Circle;
  post.radius = 0.005;
  // 0.6 m away, 10 degrees off the axis.
  post.x = 1.0 + 0.6 * std::cos(10 * std::numbers::pi / 180);
  post.y = 2.0 + 0.6 * std::sin(10 * std::numbers::pi / 180);
  w.add_obstacle(post);
  const mrpt::math::TPose2D pose{1.0, 2.0, 0.0};
  CHECK(read_once(w, pose, forward_sensor(SR3_SONAR, 30 * std::numbers::pi / 180)) ==
        Approx(0.595).margin(1e-3));
  CHECK(read_once(w, pose, forward_sensor(SR3_INFRARED, 0.0)) == 1.0);
}

TEST_CASE("a laser scan sees the room's walls", "[simulator][sensors]") {
  World w;
  add_room(w);
  RangeSensorSpec laser = forward_sensor(SR3_LASER, std::numbers::pi, 0.0);
  laser.max_range = 10.0;
  laser.beams = 181;
  std::mt19937_64 rng(1);
  std::vector<SR3_Reading> out;
  read_sensor(w, {2.0, 1.0, std::numbers::pi / 2}, laser, rng, out);
  REQUIRE(out.size() == 181);
  CHECK(out[90].range == Approx(3.0));   // straight ahead, north wall
  CHECK(out[0].range == Approx(2.0));    // east wall
  CHECK(out[180].range == Approx(2.0));  // west wall
  CHECK(out[45].range == Approx(std::sqrt(2.0) * 2.0).epsilon(1e-6));
}

TEST_CASE("moving obstacles repeat their cycle", "[simulator][world]") {
  World w;
  add_room(w);
  ObstacleSpec box;
  box.name = "cart";
  box.x = 1.0;
  box.y = 1.0;
  box.waypoints = {{3.0, 1.0}, {3.0, 3.0}, {1.0, 3.0}, {1.0, 1.0}};
  box.speed = 0.5;  // an 8 m loop: 16 s
  w.add_obstacle(box);
  w.place_robot(0.08, 0.06, {0.2, 0.2, 0.0});
  const double dt = 0.1;
  std::vector<mrpt::math::TPoint2D> first, second;
  for (int i = 0; i < 160; ++i) {
    w.step(Motion{}, dt);
    first.push_back(w.obstacle_position(0));
  }
  for (int i = 0; i < 160; ++i) {
    w.step(Motion{}, dt);
    second.push_back(w.obstacle_position(0));
  }
  CHECK(first[39].x == Approx(3.0).margin(1e-4));  // first corner after 4 s
  CHECK(first[39].y == Approx(1.0).margin(1e-4));
  for (std::size_t i = 0; i < first.size(); i += 10) {
    CHECK(second[i].x == Approx(first[i].x).margin(1e-3));
    CHECK(second[i].y == Approx(first[i].y).margin(1e-3));
  }
}

TEST_CASE("scheduled events happen at their time", "[simulator][world]") {
  World w;
  add_room(w);
  ObstacleSpec box;
  box.name = "door";
  box.x = 2.5;
  box.y = 2.0;
  box.length = 0.1;
  box.width = 0.6;
  w.add_obstacle(box);
  w.schedule({1.0, "door", EventAction::Disappear});
  w.schedule({2.0, "door", EventAction::MoveTo, 1.5, 2.0});
  w.schedule({2.0, "door", EventAction::Appear});
  w.place_robot(0.08, 0.06, {1.0, 2.0, 0.0});
  const auto sonar = forward_sensor(SR3_SONAR, 30 * std::numbers::pi / 180);
  std::vector<double> seen;
  for (int i = 0; i < 30; ++i) {
    seen.push_back(read_once(w, w.robot_pose(), sonar));
    w.step(Motion{}, 0.1);
  }
  CHECK(w.obstacle_present(0));
  CHECK(seen[5] == 1.0);                         // beyond range at 1.45 m
  CHECK(seen[25] == Approx(0.45).margin(1e-3));  // moved to 1.5 m and back
  CHECK(w.obstacle_position(0).x == Approx(1.5).margin(1e-5));
}

TEST_CASE("start poses inside obstacles or outside the world are refused",
          "[simulator][world][bad-input]") {
  World w;
  add_room(w);
  w.add_obstacle(square("crate", 2.0, 2.0, 0.5));
  CHECK_THROWS_WITH(w.place_robot(0.08, 0.06, {2.0, 2.0, 0.0}), Contains("overlaps"));
  CHECK_THROWS_WITH(w.place_robot(0.08, 0.06, {9.0, 9.0, 0.0}), Contains("outside the world"));
  CHECK_THROWS_WITH(w.place_robot(0.08, 0.06, {-0.5, 2.0, 0.0}), Contains("overlaps"));
  CHECK_NOTHROW(w.place_robot(0.08, 0.06, {1.0, 1.0, 0.0}));
}

TEST_CASE("driving into a wall is a recorded collision", "[simulator][world]") {
  World w;
  add_room(w);
  w.place_robot(0.08, 0.06, {3.8, 2.0, 0.0});
  for (int i = 0; i < 20; ++i)
    w.step({0.02, 0.0, 0.0}, 0.1);
  REQUIRE(!w.collisions().empty());
  CHECK(w.collisions().front().with == "wall");
  CHECK(w.collisions().front().where.x > 3.9);
  CHECK(w.collisions().front().cause == ContactCause::Robot);
  CHECK(w.collisions().front().robot_closing > 0);
  CHECK(w.robot_pose().x < 4.0);  // the wall held
}

TEST_CASE("a moving obstacle driving into a robot standing still is the obstacle's contact",
          "[simulator][world]") {
  const Collision c = first_cart_contact(
      {.cart_x = 1.0, .cart_to = 2.0, .cart_speed = 0.05, .robot_x = 1.3, .robot_speed = 0.0});
  CHECK(c.with == "cart");
  CHECK(c.cause == ContactCause::Other);
  CHECK(c.other_closing == Approx(0.05).margin(0.005));
  CHECK(c.robot_closing == Approx(0.0).margin(1e-3));
}

TEST_CASE("at a contact with a moving body, the one that closed the gap faster caused it",
          "[simulator][world]") {
  // A cart coming at 0.3 m/s, and the robot meeting it head on at 0.02 m/s (creeping), then at
  // 0.5 m/s (driving into it).
  for (const double robot_speed : {0.02, 0.5}) {
    const Collision c = first_cart_contact({.cart_x = 2.5,
                                            .cart_to = 0.5,
                                            .cart_speed = 0.3,
                                            .robot_x = 1.0,
                                            .robot_speed = robot_speed});
    INFO("robot at " << robot_speed << " m/s");
    CHECK(c.other_closing == Approx(0.3).margin(0.02));
    CHECK(c.robot_closing == Approx(robot_speed).margin(0.02));
    CHECK(c.cause == (robot_speed > 0.3 ? ContactCause::Robot : ContactCause::Other));
  }
}

TEST_CASE("bad sensor specs are refused by key", "[simulator][sensors][bad-input]") {
  RangeSensorSpec s;
  s.min_range = 1.0;
  s.max_range = 1.0;
  CHECK_THROWS_WITH(s.validate("sonar"), Contains("max_range"));
  s = {};
  s.noise = -0.1;
  CHECK_THROWS_WITH(s.validate("sonar"), Contains("noise"));
  s = {};
  s.aperture = 0;
  CHECK_THROWS_WITH(s.validate("sonar"), Contains("aperture_deg"));
  CHECK_NOTHROW(RangeSensorSpec{}.validate("sonar"));
}

TEST_CASE("robots see each other and collide with each other", "[simulator][world]") {
  World w;
  add_room(w);
  const auto a = w.place_robot(0.08, 0.06, {1.0, 2.0, 0.0});
  const auto b = w.place_robot(0.08, 0.06, {1.5, 2.0, std::numbers::pi});
  CHECK(w.robot_count() == 2);
  CHECK_THROWS_WITH(w.place_robot(0.08, 0.06, {1.51, 2.0, 0.0}), Contains("another robot"));
  const auto beam = forward_sensor(SR3_INFRARED, 0.0);
  // From a's front edge 0.04 m ahead of its centre to b's front face 0.04 m before its centre.
  RangeSensorSpec front = beam;
  front.x = 0.04;
  std::mt19937_64 rng(1);
  std::vector<SR3_Reading> seen_by_a, seen_by_b;
  read_sensor(w, w.robot_pose(a), front, rng, seen_by_a, a);
  read_sensor(w, w.robot_pose(b), front, rng, seen_by_b, b);
  CHECK(seen_by_a.front().range == Approx(0.42).margin(1e-4));
  CHECK(seen_by_b.front().range == Approx(0.42).margin(1e-4));
  // Head-on at 0.1 m/s each: they meet after about 2 s; both contacts are logged.
  for (int i = 0; i < 40; ++i)
    w.step({Motion{0.01, 0, 0}, Motion{0.01, 0, 0}}, 0.1);
  REQUIRE(w.collisions().size() >= 2);
  std::set<std::pair<std::size_t, std::string>> logged;
  for (const auto& c : w.collisions())
    logged.insert({c.robot, c.with});
  CHECK(logged == std::set<std::pair<std::size_t, std::string>>{{0, "robot 1"}, {1, "robot 0"}});
  CHECK(w.robot_pose(a).x < w.robot_pose(b).x);
}
