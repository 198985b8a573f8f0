#include "hycar/vital/arbitrator.h"

#include <stdexcept>

namespace hycar::vital {
namespace {

bool forbids(const Proposal& veto, const Command& c) {
  switch (veto.vetoes) {
    case Motion::None:
      return false;
    case Motion::Any:
      return true;
    case Motion::Forward:
      return c.speed > 0;
    case Motion::Reverse:
      return c.speed < 0;
  }
  return true;
}

// The behaviours' choice, then the first engaged veto that forbids it: its own command, or the
// choice with the turn its sweep allows.
Arbitration guarded(const std::vector<Proposal>& proposals, Arbitration choice) {
  choice.wanted = choice.command;
  for (std::size_t i = 0; i < proposals.size(); ++i) {
    const Proposal& p = proposals[i];
    if (!p.engaged || !p.veto)
      continue;
    if (forbids(p, choice.command)) {
      choice.command = p.command;
      choice.winner = static_cast<int>(i);
      return choice;
    }
    if (p.sweep && p.sweep->closes_in(choice.command)) {
      choice.command = p.sweep->nearest_safe(choice.command);
      choice.winner = static_cast<int>(i);
      return choice;
    }
  }
  return choice;
}

// The first engaged behaviour in priority order acts alone.
class PriorityArbitrator final : public Arbitrator {
 public:
  FusionRule rule() const override { return FusionRule::Priority; }
  Arbitration decide(const std::vector<Proposal>& proposals) const override {
    Arbitration choice;
    for (std::size_t i = 0; i < proposals.size(); ++i) {
      if (proposals[i].engaged && !proposals[i].veto) {
        choice = {proposals[i].command, static_cast<int>(i), {}};
        break;
      }
    }
    return guarded(proposals, choice);
  }
};

// The engaged behaviours' commands averaged by their weights, so that, say, avoiding an obstacle
// and heading for the target blend instead of taking turns.
class WeightedSumArbitrator final : public Arbitrator {
 public:
  FusionRule rule() const override { return FusionRule::WeightedSum; }
  Arbitration decide(const std::vector<Proposal>& proposals) const override {
    Command sum;
    double weights = 0;
    int count = 0, last = Arbitration::kNone;
    for (std::size_t i = 0; i < proposals.size(); ++i) {
      const Proposal& p = proposals[i];
      if (!p.engaged || p.veto || !(p.weight > 0))
        continue;
      sum.speed += p.weight * p.command.speed;
      sum.turn += p.weight * p.command.turn;
      weights += p.weight;
      ++count;
      last = static_cast<int>(i);
    }
    Arbitration choice;
    if (weights > 0)
      choice = {
          {sum.speed / weights, sum.turn / weights}, count == 1 ? last : Arbitration::kBlend, {}};
    return guarded(proposals, choice);
  }
};

}  // namespace

std::unique_ptr<Arbitrator> Arbitrator::create(FusionRule rule) {
  switch (rule) {
    case FusionRule::Priority:
      return std::make_unique<PriorityArbitrator>();
    case FusionRule::WeightedSum:
      return std::make_unique<WeightedSumArbitrator>();
  }
  throw std::logic_error("arbitrator: unhandled fusion rule");
}

}  // namespace hycar::vital
