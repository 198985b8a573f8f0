#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "hycar/config/config_file.h"
#include "hycar/core/input_error.h"
#include "simrob3d/fault.h"
#include "simrob3d/fault_injector.h"

using namespace simrob3d;
using Catch::Matchers::Contains;

namespace {

// Three sonars, ids 0..2, ranging 0.01..1 m.
std::vector<RangeSensorSpec> three_sonars() {
  return sonar_ring(3, {}, 0.04, 0.5, 0.01, 1.0, 0.05);
}

std::vector<FaultSpec> faults_of(const std::string& text,
                                 const std::vector<RangeSensorSpec>& sensors) {
  return faults_from_file(hycar::config::ConfigFile::from_text(text, "faults.ini"), sensors, 0.1);
}

// What each sonar reads, 0.5 m away, in frame order.
std::vector<SR3_Reading> three_readings(double range = 0.5) {
  return {{0, 0, range}, {1, 0, range}, {2, 0, range}};
}

std::string fault_error(const std::string& text) {
  try {
    faults_of(text, three_sonars());
  } catch (const hycar::InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("a fault starting past 2^31 cycles is clamped there, never active in a run",
          "[simulator][fault]") {
  // fuzz_ini's finding (UBSan): start_s = 2e16 s made 2e17 cycles, cast to int out of range.
  const auto f =
      faults_of("[fault.late]\ntype = dead_sonar\nsensor = 1\nstart_s = 2e16\nduration_s = 5\n",
                three_sonars());
  REQUIRE(f.size() == 1);
  CHECK(f[0].onset == std::numeric_limits<int>::max() - 1);
  CHECK_FALSE(f[0].active(100000));
}

TEST_CASE("a fault's window is in cycles: start_s and duration_s over the cycle time",
          "[simulator][fault]") {
  const auto f = faults_of(
      "[fault.a]\ntype = dead_sonar\nsensor = 1\nstart_s = 2.0\nduration_s = 0.5\n"
      "[fault.k]\ntype = kidnap\nstart_s = 3.05\nx = 1\ny = 2\ntheta_deg = 90\n",
      three_sonars());
  REQUIRE(f.size() == 2);
  CHECK(f[0].name == "a");
  CHECK(f[0].onset == 20);
  CHECK(f[0].end == 25);
  CHECK(f[0].sensor == 1);
  CHECK_FALSE(f[0].active(19));
  CHECK(f[0].active(20));
  CHECK(f[0].active(24));
  CHECK_FALSE(f[0].active(25));
  // A kidnap is the event of one cycle, the first at or after its start.
  CHECK(f[1].onset == 31);
  CHECK(f[1].end == 32);
}

TEST_CASE("a dead sonar reads max range, only in its window and only itself",
          "[simulator][fault]") {
  const auto sensors = three_sonars();
  FaultInjector inj(
      faults_of("[fault.d]\ntype = dead_sonar\nsensor = 1\nstart_s = 1\nduration_s = 1\n", sensors),
      sensors, 7);
  auto before = three_readings(), during = three_readings(), after = three_readings();
  inj.readings(9, before);
  inj.readings(10, during);
  inj.readings(20, after);
  CHECK(before[1].range == 0.5);
  CHECK(during[0].range == 0.5);
  CHECK(during[1].range == 1.0);
  CHECK(during[2].range == 0.5);
  CHECK(after[1].range == 0.5);
}

TEST_CASE("a stuck sonar reads its value, every sensor with sensor = all", "[simulator][fault]") {
  const auto sensors = three_sonars();
  FaultInjector inj(faults_of("[fault.s]\ntype = stuck_sonar\nsensor = all\nvalue = 0.3\nstart_s "
                              "= 0\nduration_s = 1\n",
                              sensors),
                    sensors, 7);
  auto r = three_readings(0.8);
  inj.readings(3, r);
  for (const auto& reading : r)
    CHECK(reading.range == 0.3);
}

TEST_CASE("spikes replace about `probability` of the readings, the same for the same seed",
          "[simulator][fault]") {
  const auto sensors = three_sonars();
  const auto faults = faults_of(
      "[fault.x]\ntype = spikes\nsensor = 2\nprobability = 0.2\nstart_s = 0\nduration_s = 1000\n",
      sensors);
  FaultInjector a(faults, sensors, 11), b(faults, sensors, 11), c(faults, sensors, 12);
  int spiked = 0, same = 0, differs = 0;
  const int cycles = 5000;
  for (int k = 0; k < cycles; ++k) {
    auto ra = three_readings(), rb = three_readings(), rc = three_readings();
    a.readings(k, ra);
    b.readings(k, rb);
    c.readings(k, rc);
    CHECK(ra[0].range == 0.5);
    CHECK(ra[1].range == 0.5);
    CHECK(ra[2].range >= 0.01);
    CHECK(ra[2].range <= 1.0);
    spiked += ra[2].range != 0.5 ? 1 : 0;
    same += ra[2].range == rb[2].range ? 1 : 0;
    differs += ra[2].range != rc[2].range ? 1 : 0;
  }
  // Binomial(5000, 0.2): 1000 +- 28.
  CHECK(spiked > 900);
  CHECK(spiked < 1100);
  CHECK(same == cycles);
  CHECK(differs > 0);
}

TEST_CASE("encoder dropout zeroes the odometry, slip and spinning change only the true motion",
          "[simulator][fault]") {
  const auto sensors = three_sonars();
  FaultInjector inj(faults_of("[fault.e]\ntype = encoder_dropout\nstart_s = 1\nduration_s = 1\n"
                              "[fault.s]\ntype = slip\nfactor = 0.25\nstart_s = 3\nduration_s = 1\n"
                              "[fault.w]\ntype = spinning\nstart_s = 5\nduration_s = 1\n",
                              sensors),
                    sensors, 7);
  const Motion m{0.01, 0.002, 0.04};
  // Dropout: the robot moves, the encoders report nothing.
  CHECK(inj.motion(10, m).dx == 0.01);
  CHECK(inj.odometry(10, m).dx == 0);
  CHECK(inj.odometry(10, m).dtheta == 0);
  CHECK(inj.odometry(20, m).dx == 0.01);
  // Slip: the encoders count it all, the robot makes a quarter.
  CHECK(inj.odometry(30, m).dx == 0.01);
  CHECK(inj.motion(30, m).dx == Approx(0.0025));
  CHECK(inj.motion(30, m).dtheta == Approx(0.01));
  // Spinning: the encoders count it all, the robot stays.
  CHECK(inj.odometry(50, m).dx == 0.01);
  CHECK(inj.motion(50, m).dx == 0);
  CHECK(inj.motion(50, m).dtheta == 0);
  CHECK(inj.motion(60, m).dx == 0.01);
}

TEST_CASE("a kidnap carries the robot once, at its onset", "[simulator][fault]") {
  const auto sensors = three_sonars();
  FaultInjector inj(
      faults_of("[fault.k]\ntype = kidnap\nstart_s = 2\nx = 1.5\ny = 0.5\ntheta_deg = 180\n",
                sensors),
      sensors, 7);
  CHECK_FALSE(inj.kidnap(19));
  REQUIRE(inj.kidnap(20));
  CHECK(inj.kidnap(20)->x == 1.5);
  CHECK(inj.kidnap(20)->y == 0.5);
  CHECK(inj.kidnap(20)->phi == Approx(M_PI));
  CHECK_FALSE(inj.kidnap(21));
}

TEST_CASE("delayed frames hand over the readings of delay_cycles cycles before",
          "[simulator][fault]") {
  const auto sensors = three_sonars();
  FaultInjector inj(faults_of("[fault.l]\ntype = delayed_frames\nsensor = 0\ndelay_cycles = "
                              "2\nstart_s = 0.3\nduration_s = 0.3\n",
                              sensors),
                    sensors, 7);
  std::vector<std::vector<SR3_Reading>> delivered;
  for (int k = 0; k < 8; ++k) {
    auto r = three_readings(0.1 * (k + 1));  // cycle k reads 0.1 (k + 1) m everywhere
    inj.readings(k, r);
    delivered.push_back(r);
  }
  // Cycles 3..5: sensor 0 reads as it did two cycles before, the others as now, in id order.
  for (int k = 3; k <= 5; ++k) {
    REQUIRE(delivered[k].size() == 3);
    CHECK(delivered[k][0].sensor_id == 0);
    CHECK(delivered[k][0].range == Approx(0.1 * (k - 1)));
    CHECK(delivered[k][1].range == Approx(0.1 * (k + 1)));
  }
  CHECK(delivered[2][0].range == Approx(0.3));
  CHECK(delivered[6][0].range == Approx(0.7));
}

TEST_CASE("bad fault sections are refused naming the section and key", "[simulator][fault]") {
  CHECK_THAT(fault_error("[fault.a]\ntype = melted\nduration_s = 1\n"), Contains("[fault.a] type"));
  CHECK_THAT(fault_error("[fault.a]\ntype = dead_sonar\nsensor = 3\nduration_s = 1\n"),
             Contains("[fault.a] sensor") && Contains("0..2"));
  CHECK_THAT(fault_error("[fault.a]\ntype = dead_sonar\nsensor = front\nduration_s = 1\n"),
             Contains("[fault.a] sensor"));
  CHECK_THAT(fault_error("[fault.a]\ntype = dead_sonar\nduration_s = 1\n"),
             Contains("[fault.a] sensor") && Contains("needs"));
  CHECK_THAT(fault_error("[fault.a]\ntype = stuck_sonar\nsensor = 1\nvalue = 2\nduration_s = 1\n"),
             Contains("[fault.a] value"));
  CHECK_THAT(fault_error("[fault.a]\ntype = slip\nfactor = 0.5\nsensor = 1\nduration_s = 1\n"),
             Contains("[fault.a] sensor") && Contains("does not read"));
  CHECK_THAT(fault_error("[fault.a]\ntype = slip\nfactor = 1.5\nduration_s = 1\n"),
             Contains("[fault.a] factor"));
  CHECK_THAT(fault_error("[fault.a]\ntype = spinning\nstart_s = 1\n"),
             Contains("[fault.a] duration_s"));
  CHECK_THAT(fault_error("[fault.a]\ntype = kidnap\nx = 1\ny = 1\nduration_s = 2\n"),
             Contains("[fault.a] duration_s"));
  CHECK_THAT(fault_error("[fault.a]\ntype = delayed_frames\nsensor = all\nduration_s = 1\n"),
             Contains("[fault.a] delay_cycles"));
  CHECK_THAT(
      fault_error("[fault.a]\ntype = spikes\nsensor = 0\nprobability = -0.1\nduration_s = 1\n"),
      Contains("[fault.a] probability"));
}

TEST_CASE("a fault section is written back as it reads", "[simulator][fault]") {
  const auto sensors = three_sonars();
  const auto faults = faults_of(
      "[fault.k]\ntype = kidnap\nstart_s = 2\nx = 1.5\ny = 0.5\ntheta_deg = 180\n"
      "[fault.s]\ntype = spikes\nsensor = all\nprobability = 0.1\nstart_s = 1\nduration_s = 2\n",
      sensors);
  std::ostringstream out;
  write_faults(out, faults);
  // Only the keys each type reads, so that the dump loads again.
  CHECK_THAT(out.str(), !Contains("\nfactor = "));
  const auto again = faults_of(out.str(), sensors);
  REQUIRE(again.size() == 2);
  std::ostringstream out2;
  write_faults(out2, again);
  CHECK(out.str() == out2.str());
  CHECK(again[1].options.type == FaultType::Spikes);
  CHECK_FALSE(again[1].sensor);
}
