#include "hycar/vital/arbitrator.h"

#include <stdexcept>

namespace hycar::vital {
namespace {

const Proposal* first_veto(const std::vector<Proposal>& proposals) {
  for (const auto& p : proposals) {
    if (p.engaged && p.veto)
      return &p;
  }
  return nullptr;
}

// The first engaged behaviour in priority order acts alone.
class PriorityArbitrator final : public Arbitrator {
 public:
  FusionRule rule() const override { return FusionRule::Priority; }
  Command arbitrate(const std::vector<Proposal>& proposals) const override {
    if (const Proposal* v = first_veto(proposals))
      return v->command;
    for (const auto& p : proposals) {
      if (p.engaged)
        return p.command;
    }
    return {};
  }
};

// The engaged behaviours' commands averaged by their weights, so that, say, avoiding an obstacle
// and heading for the target blend instead of taking turns.
class WeightedSumArbitrator final : public Arbitrator {
 public:
  FusionRule rule() const override { return FusionRule::WeightedSum; }
  Command arbitrate(const std::vector<Proposal>& proposals) const override {
    if (const Proposal* v = first_veto(proposals))
      return v->command;
    Command sum;
    double weights = 0;
    for (const auto& p : proposals) {
      if (!p.engaged || !(p.weight > 0))
        continue;
      sum.speed += p.weight * p.command.speed;
      sum.turn += p.weight * p.command.turn;
      weights += p.weight;
    }
    if (weights <= 0)
      return {};
    return {sum.speed / weights, sum.turn / weights};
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
