#include "coordinator/policy/rollout.h"

#include <limits>

#include "coordinator/policy/removals.h"

namespace sda {

Rollout roll_out(Policy& policy, const Configuration& root, JobDispatcher& dispatcher,
                 const PlannerSettings& settings) {
  Rollout out;
  Configuration now = root;
  while (now.objects.size() > 1) {
    Decision d = policy.decide(now, false);
    out.simulations += d.simulations;
    out.planning_time += d.planning_time;
    bool removed = false;
    for (int object : d.preference) {
      auto known = d.simulated.find(object);
      Outcome outcome = known != d.simulated.end() ? known->second
                                                   : simulate_removals(dispatcher, settings, now, {object}).at(object);
      if (known == d.simulated.end()) ++out.simulations;
      const double cost = outcome.cost(settings.cost);
      if (outcome.status == OutcomeStatus::out_of_workspace) {  // a robot would do it: the order fails here
        out.sequence.order.push_back(object);
        out.sequence.cost = std::numeric_limits<double>::infinity();
        out.stopped = outcome.message;
        return out;
      }
      if (has_infinite_cost(outcome.status)) continue;  // not removable: the robot tries its next choice
      PlanStep step;
      step.object = object;
      step.cost = cost;
      step.outcome = outcome;
      out.sequence.order.push_back(object);
      out.sequence.cost += cost;
      out.sequence.steps.push_back(std::move(step));
      now = outcome.child;  // with finite drops, without what fell out
      removed = true;
      break;
    }
    if (!removed) {
      out.sequence.cost = std::numeric_limits<double>::infinity();
      out.stopped = "no object of " + std::to_string(now.objects.size()) + " left can be removed";
      return out;
    }
  }
  if (!now.objects.empty()) {
    PlanStep last;
    last.object = now.objects.front();
    last.simulated = false;
    out.sequence.order.push_back(last.object);
    out.sequence.steps.push_back(last);
  }
  out.complete = true;
  return out;
}

}  // namespace sda
