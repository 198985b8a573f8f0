#include <catch2/catch.hpp>

#include <vector>

#include "hycar/vital/arbitrator.h"
#include "support/ring_robot.h"

using hycar::vital::Arbitration;
using hycar::vital::Arbitrator;
using hycar::vital::FusionRule;
using hycar::vital::Proposal;

namespace {

Proposal engaged(double speed, double turn, double weight = 1, bool veto = false) {
  Proposal p;
  p.engaged = true;
  p.veto = veto;
  p.command = {speed, turn};
  p.weight = weight;
  return p;
}

}  // namespace

TEST_CASE("arbitrator, priority: the first engaged behaviour acts alone", "[vital]") {
  const auto a = Arbitrator::create(FusionRule::Priority);
  CHECK(a->rule() == FusionRule::Priority);
  const auto c = a->arbitrate({Proposal{}, engaged(0.1, 0.2), engaged(0.05, -0.3)});
  CHECK(c.speed == 0.1);
  CHECK(c.turn == 0.2);
}

TEST_CASE("arbitrator, weighted sum: engaged commands averaged by weight", "[vital]") {
  const auto a = Arbitrator::create(FusionRule::WeightedSum);
  const auto c = a->arbitrate({engaged(0.1, 0.4, 3), Proposal{}, engaged(0.2, -0.4, 1)});
  CHECK(c.speed == Approx(0.125));
  CHECK(c.turn == Approx(0.2));
  // A zero weight takes no part.
  const auto d = a->arbitrate({engaged(0.1, 0.4, 1), engaged(9, 9, 0)});
  CHECK(d.speed == Approx(0.1));
}

TEST_CASE("arbitrator: a veto wins under either rule, wherever it stands", "[vital]") {
  for (const FusionRule rule : {FusionRule::Priority, FusionRule::WeightedSum}) {
    const auto a = Arbitrator::create(rule);
    const auto c = a->arbitrate({engaged(0.1, 0.2), engaged(0.0, 0.0, 1, true)});
    CHECK(c.speed == 0.0);
    CHECK(c.turn == 0.0);
  }
}

TEST_CASE("arbitrator: with nothing engaged the robot stands still", "[vital]") {
  for (const FusionRule rule : {FusionRule::Priority, FusionRule::WeightedSum}) {
    const auto c = Arbitrator::create(rule)->arbitrate({Proposal{}, Proposal{}});
    CHECK(c.speed == 0.0);
    CHECK(c.turn == 0.0);
    CHECK(Arbitrator::create(rule)->arbitrate({}).speed == 0.0);
  }
}

TEST_CASE("arbitrator: the decision names whose command it is", "[vital]") {
  const auto priority = Arbitrator::create(FusionRule::Priority);
  CHECK(priority->decide({Proposal{}, engaged(0.1, 0.2), engaged(0.05, -0.3)}).winner == 1);
  CHECK(priority->decide({engaged(0.1, 0.2), engaged(0.0, 0.0, 1, true)}).winner == 1);
  CHECK(priority->decide({Proposal{}}).winner == Arbitration::kNone);
  const auto blend = Arbitrator::create(FusionRule::WeightedSum);
  CHECK(blend->decide({engaged(0.1, 0.4), engaged(0.2, -0.4)}).winner == Arbitration::kBlend);
  CHECK(blend->decide({Proposal{}, engaged(0.2, -0.4)}).winner == 1);
}

TEST_CASE("arbitrator: a veto of forward motion lets the robot back away", "[vital]") {
  Proposal wall_ahead = engaged(0, 0, 1, true);
  wall_ahead.vetoes = hycar::vital::Motion::Forward;
  for (const FusionRule rule : {FusionRule::Priority, FusionRule::WeightedSum}) {
    const auto a = Arbitrator::create(rule);
    const auto back = a->decide({wall_ahead, engaged(-0.05, 0.3)});
    CHECK(back.command.speed == -0.05);
    CHECK(back.winner == 1);
    const auto ahead = a->decide({wall_ahead, engaged(0.1, 0.3)});
    CHECK(ahead.command.speed == 0.0);
    CHECK(ahead.winner == 0);
    CHECK(ahead.wanted.speed == 0.1);  // what was asked, for the go-back behaviour's stall check
  }
}

TEST_CASE("arbitrator: a veto's sweep narrows the turn, and only when it closes in", "[vital]") {
  const hycar::RobotModel robot = hycar::test::ring_robot();
  Proposal beside = engaged(0, 0, 1, true);
  beside.vetoes = hycar::vital::Motion::None;
  beside.sweep = std::make_shared<const hycar::vital::FootprintSweep>(
      robot, std::vector<mrpt::math::TPoint2D>{{-0.04, 0.04}, {-0.03, 0.04}}, 0.03, 0.5);
  for (const FusionRule rule : {FusionRule::Priority, FusionRule::WeightedSum}) {
    const auto a = Arbitrator::create(rule);
    const auto right = a->decide({beside, engaged(0.05, -0.6)});
    CHECK(right.winner == 0);
    CHECK(right.command.speed == 0.05);
    CHECK(right.command.turn > -0.6);
    CHECK(right.wanted.turn == -0.6);
    const auto straight = a->decide({beside, engaged(0.05, 0.0)});
    CHECK(straight.winner == 1);
    CHECK(straight.command.speed == 0.05);
  }
}
