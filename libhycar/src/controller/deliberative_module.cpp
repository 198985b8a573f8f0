#include "hycar/controller/deliberative_module.h"

#include "hycar/deliberative/place.h"
#include "hycar/deliberative/planning_map.h"

namespace hycar::controller {

DeliberativeModule::DeliberativeModule(const deliberative::PlannerOptions& options,
                                       std::shared_ptr<const deliberative::PlanningMap> map,
                                       Board& board)
    : map_(map),
      planner_(deliberative::GlobalPlanner::create(options, std::move(map))),
      board_(board),
      out_(board.plan.claim_writer()) {}

void DeliberativeModule::step(const SensorFrame& frame) {
  const auto request = board_.plan_request.read();
  if (!request || request->id <= answered_)
    return;
  answered_ = request->id;
  const auto overlay = board_.overlay.read();
  deliberative::PlanRequest r;
  r.overlay = overlay ? overlay->overlay : nullptr;
  r.goal = request->goal;
  r.start = deliberative::nearest_passable(*map_, r.overlay.get(), request->start)
                .value_or(request->start);
  PlanSlot plan;
  plan.request_id = request->id;
  plan.path = planner_->plan(r);
  out_.publish(std::move(plan), frame.cycle);
}

}  // namespace hycar::controller
