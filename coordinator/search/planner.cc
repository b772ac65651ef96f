#include "coordinator/search/planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <queue>
#include <set>

namespace sda {

std::string_view to_string(SearchMode mode) { return mode == SearchMode::paper ? "paper" : "best"; }

std::string_view to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::optimal:
      return "optimal";
    case PlanStatus::gap_reached:
      return "gap_reached";
    case PlanStatus::time_limit:
      return "time_limit";
    case PlanStatus::interrupted:
      return "interrupted";
  }
  return "?";
}

double Plan::gap() const {
  if (ranked.empty()) return std::numeric_limits<double>::infinity();
  const double best = ranked.front().cost;
  if (lower_bound >= best) return 0;
  return best > 0 ? (best - lower_bound) / best : std::numeric_limits<double>::infinity();
}

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// [s] how long a wait for outcomes lasts before the termination condition is checked again:
// a farm with no worker must still stop at its time limit or on a signal.
constexpr double kTerminationCheck = 0.1;
using Clock = std::chrono::steady_clock;

// One node on the search path: the configuration before its children's removals.
struct Node {
  Configuration configuration;
  double cost = 0;           // accumulated from the root
  std::vector<int> removed;  // objects taken out so far, in order
  std::vector<PlanStep> steps;
  bool under_reused = false;  // below a node whose outcome came from the cache
  // Its place in the search's visiting order: each step's cost and its object's rank among its
  // siblings. Cheapest child first, equal costs in object order, so a node is visited before
  // every node whose key is lexicographically greater (when neither is cut).
  std::vector<std::pair<double, int>> visit_key;
};

// Thrown by the search's stop check to unwind the recursion; caught in Search::run.
struct SearchStopped {
  PlanStatus status;
};

// A child of the node being expanded: removing `active`, with its outcome once known.
struct Child {
  int active = -1;
  std::int64_t job = -1;  // the simulation asked for it, or −1
  bool have = false;
  bool from_cache = false;
  bool speculative = false;  // its job was asked for ahead of the search
  Outcome outcome;
};

class Search {
 public:
  Search(const Scene& scene, JobDispatcher& dispatcher, const PlannerSettings& settings, const PlannerHooks& hooks)
      : scene_(scene), dispatcher_(dispatcher), settings_(settings), hooks_(hooks), cache_(settings.tolerance) {}

  void preload(const Configuration& configuration, int active, const Outcome& outcome) {
    if (!settings_.use_cache) return;
    cache_.store(configuration, active, outcome);
    warm_start_.store(configuration, active, outcome);
  }

  Plan run(const Configuration& root) {
    start_ = now();
    const int n = static_cast<int>(root.objects.size());
    stats_.full_tree = full_tree_size(n);
    root_bound_ = lower_bound(root.objects.size());
    for (std::size_t i = 0; i < root.objects.size(); ++i) rank_[root.objects[i]] = static_cast<int>(i);
    stats_.root = 1;
    Node node;
    node.configuration = root;
    PlanStatus status = PlanStatus::optimal;
    try {
      if (n == 1) {
        record({root.objects[0]}, 0, {last_step(root.objects[0])});
      } else if (n > 1) {
        expand(node);
      }
    } catch (const SearchStopped& stopped) {
      status = stopped.status;
    }
    drain(status == PlanStatus::interrupted || status == PlanStatus::time_limit);
    Plan plan;
    plan.status = status;
    // Ended: nothing is open, and the best sequence is the bound (infinity: none exists).
    plan.lower_bound = status == PlanStatus::optimal ? best() : stopped_lower_bound_;
    stats_.unexplored = std::max<std::int64_t>(0, stats_.full_tree - stats_.nodes_accounted());
    plan.ranked = ranked_;
    if (ranked_.empty()) plan.partial = partial_;
    stats_.cache_entries = static_cast<std::int64_t>(cache_.size());
    stats_.warm_start_entries = static_cast<std::int64_t>(warm_start_.size());
    stats_.warm_start_reused = static_cast<std::int64_t>(warm_start_used_.size());
    plan.statistics = stats_;
    plan.tree = std::move(tree_);
    plan.tree_nodes_left_out = tree_nodes_left_out_;
    plan.wall_time = elapsed();
    plan.time_to_first_sequence = first_sequence_time_;
    return plan;
  }

 private:
  // Admissible cost-to-go from a configuration of k objects: each of the k − 1 simulated
  // steps still to come has passive objects, so a volume cost of at least 1. With finite drops
  // a step may take d objects out with it, and then costs at least 1 + d (step_cost()).
  double lower_bound(std::size_t k) const {
    return settings_.mode == SearchMode::best && is_volume_cost(settings_.cost) && k > 0 ? k - 1.0 : 0.0;
  }
  // The bound below a known outcome: from its child, which objects that fell out have left.
  double lower_bound_below(const Outcome& o) const { return lower_bound(o.child.objects.size()); }
  // The cost a sequence must beat to enter the top K.
  double limit() const { return static_cast<int>(ranked_.size()) < settings_.top_k ? kInfinity : ranked_.back().cost; }
  // Whether a branch whose completions cost at least `value` is cut. The paper stops at
  // "reaches"; mode best keeps ties, so that the tie-break by order can decide them.
  bool cut(double value) const {
    value = on_grid(value);
    return settings_.mode == SearchMode::paper ? value >= limit() : value > limit();
  }
  // With a resolution R, every cost the search compares is a whole multiple of R, computed as
  // R · n from the integer n: equal sums are then equal to the bit, in any order of addition, and
  // ties go to the object order. Infinity stays infinite.
  double on_grid(double x) const {
    const double r = settings_.resolution;
    return r > 0 && std::isfinite(x) ? r * std::round(x / r) : x;
  }
  // Half a grid step: a budget this much looser stops only simulations whose rounded cost is cut.
  double half_step() const { return settings_.resolution / 2; }
  // How much looser than the cut a job's budget is: enough that no sum's rounding stops a
  // simulation whose cost ties with the K-th best (wall8's orders of the same cartons differ in
  // the last bit), since a stop that does not cut is simulated again without a budget.
  static double slack(double offset) { return 1e-9 * (1 + std::abs(offset)); }

  void expand(const Node& node) {
    const std::size_t k = node.configuration.objects.size();
    std::vector<Child> children;
    for (int object : node.configuration.objects) {
      Child c;
      c.active = object;
      children.push_back(std::move(c));
    }
    for (Child& c : children) request(node, c);

    std::vector<Child*> order;
    for (Child& c : children) order.push_back(&c);
    // On the stack from here, so that speculation while its children are awaited knows them open.
    Frame frame{node.cost, k, &node.removed, &order, 0};
    const FrameOnStack on_stack(frames_, frame);
    if (settings_.mode == SearchMode::best) {
      for (const Child& c : children)
        if (c.have) propose(node, c.active, c.outcome);
      for (Child* c : order) obtain(node, *c);
      std::stable_sort(order.begin(), order.end(), [&](const Child* a, const Child* b) {
        return step_cost(a->outcome) < step_cost(b->outcome);  // equal costs keep object order
      });
    }
    for (std::size_t i = 0; i < order.size(); ++i) {
      frame.current = i;
      check_termination();
      if (cut(node.cost + lower_bound(k))) {
        // Everything left of this node is cut: each remaining child and its subtree.
        for (std::size_t j = i; j < order.size(); ++j) {
          tree_node(node, order[j]->active, "bound", order[j]->have ? step_cost(order[j]->outcome) : kInfinity);
          if (order[j]->have && !order[j]->from_cache)
            ++stats_.simulated, prune(node, full_tree_size(k - 1) - 1, "bound");
          else
            prune(node, full_tree_size(k - 1), "bound");
        }
        return;
      }
      Child& c = *order[i];
      obtain(node, c);
      visit(node, c);
    }
    if (std::all_of(order.begin(), order.end(), [](const Child* c) { return has_infinite_cost(c->outcome.status); }))
      dead_end(node, order);
  }

  // A node none of whose removals can be done: the end of a partial plan. The longest is kept,
  // then the cheapest, then the least by object indices, so that any number of simulators
  // keeps the same one.
  void dead_end(const Node& node, const std::vector<Child*>& children) {
    if (partial_) {
      const RankedSequence& kept = partial_->taken;
      const bool better = node.removed.size() != kept.order.size() ? node.removed.size() > kept.order.size()
                          : node.cost != kept.cost                 ? node.cost < kept.cost
                                                                   : node.removed < kept.order;
      if (!better) return;
    }
    PartialPlan p;
    p.taken = {node.removed, node.cost, node.steps};
    for (int object : node.configuration.objects)
      for (const Child* c : children)
        if (c->active == object) p.left.push_back({object, c->outcome.status, c->outcome.message});
    partial_ = std::move(p);
  }

  // A step's cost, on the grid. A volume cost of a step with passive objects stays at least 1,
  // and one that drops d objects at least d more, which the lower bound counts on, whatever the
  // resolution and whatever statistic over samples made it.
  double step_cost(const Outcome& o) const {
    const double c = o.cost(settings_.cost);
    const double q = on_grid(c);
    if (!is_volume_cost(settings_.cost) || has_infinite_cost(o.status)) return q;
    const double least = (o.child.objects.empty() ? 0.0 : 1.0) + static_cast<double>(o.dropped.size());
    return c >= 1 || !o.dropped.empty() ? std::max(q, least) : q;
  }

  // A node being expanded, for the global lower bound: its children in visiting order, of which
  // `current` is being visited and those after it are still open.
  struct Frame {
    double cost;
    std::size_t k;
    const std::vector<int>* removed;  // the node's path from the root
    const std::vector<Child*>* order;
    std::size_t current;
  };
  // Pushes a frame for the scope of one expansion, popped on every way out (stops included).
  class FrameOnStack {
   public:
    FrameOnStack(std::vector<const Frame*>& frames, const Frame& frame) : frames_(frames) { frames_.push_back(&frame); }
    ~FrameOnStack() { frames_.pop_back(); }
    FrameOnStack(const FrameOnStack&) = delete;
    FrameOnStack& operator=(const FrameOnStack&) = delete;

   private:
    std::vector<const Frame*>& frames_;
  };

  double best() const { return ranked_.empty() ? kInfinity : ranked_.front().cost; }

  // No removal order costs less: the least of the best sequence and, over every open node, its
  // cost so far plus the admissible bound on the rest. A child being visited is represented by
  // the frame above it, if it has one; the deepest frame's current child by its own bound.
  double global_lower_bound() const {
    double bound = best();
    if (frames_.empty()) bound = std::min(bound, root_bound_);  // the root's children not asked for yet
    for (std::size_t f = 0; f < frames_.size(); ++f) {
      const Frame& frame = *frames_[f];
      const bool deepest = f + 1 == frames_.size();
      for (std::size_t j = deepest ? frame.current : frame.current + 1; j < frame.order->size(); ++j) {
        const Child& c = *(*frame.order)[j];
        if (c.have && has_infinite_cost(c.outcome.status)) continue;
        const double value = c.have ? frame.cost + step_cost(c.outcome) + lower_bound_below(c.outcome)
                                    : frame.cost + lower_bound(frame.k);
        bound = std::min(bound, value);
      }
    }
    return bound;
  }

  // Throws SearchStopped when the settings' termination condition holds.
  void check_termination() {
    std::optional<PlanStatus> stop;
    if (settings_.interrupt && settings_.interrupt->load()) {
      stop = PlanStatus::interrupted;
    } else if (elapsed() >= settings_.time_limit) {
      stop = PlanStatus::time_limit;
    } else if (settings_.gap > 0 && !ranked_.empty()) {
      const double bound = global_lower_bound();
      if (best() - bound <= settings_.gap * best()) stop = PlanStatus::gap_reached;
    }
    if (!stop) return;
    stopped_lower_bound_ = global_lower_bound();
    throw SearchStopped{*stop};
  }

  // Finds the child's outcome in the cache, or asks for its simulation.
  void request(const Node& node, Child& c) {
    if (take_from_cache(node, c)) return;
    if (auto it = prefetched_.find(exact_key(node.configuration, c.active)); it != prefetched_.end()) {
      c.job = it->second.job;  // already asked for while a simulator was idle
      c.speculative = true;
      prefetched_.erase(it);
      return;
    }
    submit(node, c, static_cast<std::int64_t>(node.removed.size()));  // deeper first; siblings in order
  }

  // budget < 0: the current limit's; otherwise that budget, and no later bound may stop it.
  void submit(const Node& node, Child& c, std::int64_t priority, double budget = -1) {
    Job job;
    job.id = next_job_++;
    job.configuration = node.configuration;
    job.active = c.active;
    job.cost = settings_.cost;
    job.weights = settings_.weights;
    const std::size_t k = node.configuration.objects.size();
    const double offset = node.cost + lower_bound(k - 1);
    job.budget_offset = offset - half_step() - slack(offset);  // the farm's live budgets too
    job.budget = budget >= 0 ? budget : limit() - job.budget_offset;
    job.live_bounds = budget < 0;
    job.record_trajectories = settings_.record_trajectories;
    job.local = settings_.local;
    job.engine = settings_.engine;
    job.sampling = settings_.sampling;
    job.priority = priority;
    job.drops = settings_.drops;
    dispatcher_.submit(job);
    ++in_flight_;
    c.job = job.id;
    if (settings_.mode == SearchMode::best) asked_[job.id] = {place_of(node), c.active};
  }

  // Speculation. While a simulator would idle, ask for the children of the node known but not
  // yet expanded that the search would visit first (Node::visit_key), unless the bound already
  // cuts it. Candidates come from every outcome that arrives, speculative ones included, so
  // speculation runs as far ahead as the idle simulators allow. Its jobs come after any the
  // search waits on; the search consumes them (or not) only when it gets there, so the plan is
  // unchanged. Returns false when there is nothing to speculate on.
  bool speculate() {
    while (!candidates_.empty()) {
      const Candidate top = candidates_.top();
      candidates_.pop();
      const Node& next = top.node;
      if (cut(top.value)) continue;
      std::vector<double> key = exact_key(next.configuration, -1);
      if (speculated_nodes_.count(key) || !open(next.removed)) continue;
      // Now and then, and at the cap, drop what the search has left behind.
      const std::size_t cap = settings_.record_trajectories ? kMaxSpeculatedNodesWithTrajectories : kMaxSpeculatedNodes;
      if (speculated_nodes_.size() >= cap || ++speculated_since_forgetting_ >= kForgetEvery) {
        forget_closed_speculation();
        speculated_since_forgetting_ = 0;
        if (speculated_nodes_.size() >= cap) return false;
      }
      speculated_nodes_[std::move(key)] = next.removed;
      bool submitted = false;
      for (int object : next.configuration.objects) {
        if (settings_.use_cache) {
          if (const Outcome* hit = cache_.find(next.configuration, object)) {
            propose(next, object, *hit);
            continue;
          }
        }
        std::vector<double> job_key = exact_key(next.configuration, object);
        if (prefetched_.count(job_key)) continue;
        Child g;
        g.active = object;
        submit(next, g, kSpeculationPriority);  // among equals first asked, first run: visiting order
        std::vector<int> path = next.removed;
        path.push_back(object);
        prefetched_[std::move(job_key)] = {g.job, std::move(path)};
        submitted = true;
      }
      if (submitted) return true;
    }
    return false;
  }

  // A node without its steps (their outcomes), for speculation to remember.
  static Node place_of(const Node& node) {
    Node place;
    place.configuration = node.configuration;
    place.cost = node.cost;
    place.removed = node.removed;
    place.visit_key = node.visit_key;
    return place;
  }

  // A node the search may expand: the child that removing `active` from `parent` gives.
  void propose(const Node& parent, int active, const Outcome& outcome) {
    if (settings_.mode != SearchMode::best || outcome.status != OutcomeStatus::ok) return;
    if (outcome.child.objects.size() < 2) return;  // one object left or none: nothing to simulate below it
    Candidate c;
    c.node.configuration = outcome.child;
    c.node.cost = on_grid(parent.cost + step_cost(outcome));
    c.node.removed = parent.removed;
    c.node.removed.push_back(active);
    c.node.visit_key = parent.visit_key;
    c.node.visit_key.emplace_back(step_cost(outcome), rank_[active]);
    c.value = c.node.cost + lower_bound_below(outcome);
    c.by_bound = settings_.speculation == SpeculationOrder::bound;
    if (candidates_.size() >= kMaxCandidates) keep_useful_candidates();
    if (candidates_.size() < kMaxCandidates) candidates_.push(std::move(c));
  }

  // Drops the candidates the search can no longer use: cut, or in a subtree it has left.
  void keep_useful_candidates() {
    std::priority_queue<Candidate> kept;
    for (; !candidates_.empty(); candidates_.pop())
      if (!cut(candidates_.top().value) && open(candidates_.top().node.removed)) kept.push(candidates_.top());
    candidates_ = std::move(kept);
  }

  // Whether the search has still to visit the node at `path`: below an expansion under way, at
  // or after the child it is visiting.
  bool open(const std::vector<int>& path) const {
    for (std::size_t f = frames_.size(); f-- > 0;) {
      const Frame& frame = *frames_[f];
      const std::vector<int>& at = *frame.removed;
      if (at.size() >= path.size() || !std::equal(at.begin(), at.end(), path.begin())) continue;
      const int next = path[at.size()];
      for (std::size_t j = frame.current; j < frame.order->size(); ++j)
        if ((*frame.order)[j]->active == next) return true;
      return false;
    }
    return false;
  }

  // Drops speculation below nodes the search has left: their outcomes can no longer be used.
  void forget_closed_speculation() {
    for (auto it = prefetched_.begin(); it != prefetched_.end();) {
      if (open(it->second.path)) {
        ++it;
        continue;
      }
      if (arrived_.erase(it->second.job) == 0) discard_.insert(it->second.job);
      it = prefetched_.erase(it);
    }
    for (auto it = speculated_nodes_.begin(); it != speculated_nodes_.end();)
      it = open(it->second) ? std::next(it) : speculated_nodes_.erase(it);
  }

  // The configuration's exact bits and the active object: prefetched jobs are matched exactly.
  static std::vector<double> exact_key(const Configuration& c, int active) {
    std::vector<double> key{static_cast<double>(active)};
    append_exact(key, c);
    return key;
  }

  bool take_from_cache(const Node& node, Child& c) {
    if (!settings_.use_cache) return false;
    const Outcome* hit = cache_.find(node.configuration, c.active);
    if (!hit) return false;
    // A simulation stopped early only proves a lower bound: good enough only if it still cuts.
    if (hit->status == OutcomeStatus::exceeds_budget && !cut(node.cost + step_cost(*hit) + lower_bound_below(*hit)))
      return false;
    c.outcome = *hit;
    c.have = c.from_cache = true;
    // Entries never change once preloaded, so their addresses name them.
    if (const Outcome* logged = warm_start_.find(node.configuration, c.active)) warm_start_used_.insert(logged);
    return true;
  }

  void obtain(const Node& node, Child& c) {
    if (c.have) return;
    // Outcomes consumed since the request may now answer it: prefer them, as one simulator would.
    if (take_from_cache(node, c)) return;  // the job asked for, if any, was unnecessary
    if (c.job < 0) request(node, c);
    c.outcome = wait_for(c.job);
    c.have = true;
    const std::size_t k = node.configuration.objects.size();
    const double offset = node.cost + lower_bound(k - 1);
    const double budget = limit() - offset + half_step() + slack(offset);
    if (c.speculative && c.outcome.status != OutcomeStatus::exceeds_budget && is_monotone_cost(settings_.cost) &&
        c.outcome.dropped.empty() && c.outcome.costs.value(settings_.cost) > budget) {
      // Asked for ahead of the search, under a looser budget than it has now, and its cost passed
      // the budget on the way to its end (ok, or a failure such as active_moved): a simulation
      // asked for now would have stopped there. Take what that one would have proven, so that the
      // cache and the statistics do not depend on how far ahead the simulators ran. Where that
      // proof would not cut (a tie with the K-th best, passed by a rounding), the simulation asked
      // now would be asked again without a budget (below) and give this very outcome: keep it.
      Outcome stopped = c.outcome;
      stopped.status = OutcomeStatus::exceeds_budget;
      if (cut(node.cost + step_cost(stopped) + lower_bound_below(stopped))) c.outcome = std::move(stopped);
    }
    if (c.outcome.status == OutcomeStatus::exceeds_budget &&
        !cut(node.cost + step_cost(c.outcome) + lower_bound_below(c.outcome))) {
      // The budget was passed by less than the rounding of the sums that test the cut (ties:
      // every step costing 1.0000). Never act on a bound that does not cut: simulate it to the
      // end, without a budget and deaf to the farm's live bounds, so that asking again cannot
      // give the same answer again (a worker applying the live bound did, and a budget-stopped
      // step, with its half-simulated child, got into a farm's best sequence).
      submit(node, c, static_cast<std::int64_t>(node.removed.size()), kInfinity);
      --used_;  // the budgeted answer is not used
      c.outcome = wait_for(c.job);
    }
    count_grasps(c.outcome);
    if (settings_.use_cache) cache_.store(node.configuration, c.active, c.outcome);
    if (hooks_.outcome) hooks_.outcome(node.configuration, c.active, c.outcome);
  }

  void count_grasps(const Outcome& o) {
    stats_.simulation_wall_time += o.stats.wall_time;
    if (o.attempts.empty()) return;
    ++stats_.fallbacks;
    stats_.grasps_given_up += static_cast<std::int64_t>(o.attempts.size());
    for (const GraspAttempt& a : o.attempts) stats_.given_up_wall_time += a.wall_time;
  }

  Outcome wait_for(std::int64_t job) {
    while (!arrived_.count(job)) {
      if ((settings_.interrupt && settings_.interrupt->load()) || elapsed() >= settings_.time_limit)
        check_termination();
      while (in_flight_ < dispatcher_.capacity() && speculate()) {
      }
      std::optional<Outcome> arrived = dispatcher_.wait_any_for(kTerminationCheck);
      if (!arrived) continue;  // nothing yet: the termination check runs again
      Outcome o = std::move(*arrived);
      --in_flight_;
      ++stats_.simulations_run;
      if (auto it = asked_.find(o.job_id); it != asked_.end()) {
        propose(it->second.parent, it->second.active, o);
        asked_.erase(it);
      }
      if (discard_.erase(o.job_id) == 0) arrived_[o.job_id] = std::move(o);
      report_progress();
    }
    Outcome o = std::move(arrived_[job]);
    arrived_.erase(job);
    ++used_;
    return o;
  }

  void visit(const Node& node, const Child& c) {
    const std::size_t k = node.configuration.objects.size();
    const bool reused = node.under_reused || c.from_cache;
    if (c.from_cache) {
      ++stats_.known_subtree;
    } else {
      ++stats_.simulated;
      const double cost = step_cost(c.outcome);
      if (std::isfinite(cost) && cost > settings_.threshold) ++stats_.significant;
    }
    const std::int64_t below = full_tree_size(k - 1) - 1;
    Node child_node = node;
    child_node.under_reused = reused;
    const double step = step_cost(c.outcome);
    if (has_infinite_cost(c.outcome.status)) {
      tree_node(node, c.active, reused ? "cached" : std::string(to_string(c.outcome.status)), step);
      prune(child_node, below, std::string(to_string(c.outcome.status)));
      return;
    }
    if (cut(node.cost + step + lower_bound_below(c.outcome))) {
      tree_node(node, c.active, "bound", step);
      prune(child_node, below, "bound");
      return;
    }
    // Objects that fell out take their subtrees with them: those orders do not exist.
    const std::size_t left = c.outcome.child.objects.size();
    if (left + 1 < k)
      prune(child_node, below - std::max<std::int64_t>(0, full_tree_size(static_cast<int>(left)) - 1),
            "out_of_workspace");
    tree_node(node, c.active, reused ? "cached" : "simulated", step);
    child_node.configuration = c.outcome.child;
    child_node.cost = on_grid(node.cost + step);
    child_node.removed.push_back(c.active);
    child_node.visit_key.emplace_back(step, rank_[c.active]);
    child_node.steps.push_back({c.active, step, true, c.outcome});
    if (left == 0) {  // the rest fell out with it
      record(child_node.removed, child_node.cost, child_node.steps);
    } else if (left == 1) {
      const int last = child_node.configuration.objects.front();
      child_node.removed.push_back(last);
      child_node.steps.push_back(last_step(last));
      keep_tree_node({child_node.removed, "last", 0.0});
      record(child_node.removed, child_node.cost, child_node.steps);
    } else {
      expand(child_node);
    }
  }

  void tree_node(const Node& parent, int active, const std::string& outcome, double cost) {
    std::vector<int> path = parent.removed;
    path.push_back(active);
    keep_tree_node({std::move(path), outcome, cost});
  }

  // The report's picture of the tree is bounded; the search is not.
  void keep_tree_node(TreeNode node) {
    if (tree_.size() < settings_.max_tree_nodes)
      tree_.push_back(std::move(node));
    else
      ++tree_nodes_left_out_;
  }

  PlanStep last_step(int object) const {
    PlanStep s;
    s.object = object;
    s.simulated = false;  // nothing is left to disturb: cost 0 (docs/costs.md)
    return s;
  }

  void prune(const Node& under, std::int64_t nodes, const std::string& reason) {
    if (nodes == 0) return;
    if (under.under_reused)
      stats_.known_subtree = saturating_add(stats_.known_subtree, nodes);
    else if (reason == "bound")
      stats_.bound = saturating_add(stats_.bound, nodes);
    else if (reason == "active_moved")
      stats_.active_moved = saturating_add(stats_.active_moved, nodes);
    else if (reason == "out_of_workspace")
      stats_.out_of_workspace = saturating_add(stats_.out_of_workspace, nodes);
    else if (reason == "gripper_blocked")
      stats_.gripper_blocked = saturating_add(stats_.gripper_blocked, nodes);
    else if (reason == "planning_failure")
      stats_.planning_failure = saturating_add(stats_.planning_failure, nodes);
    else
      stats_.other_failure = saturating_add(stats_.other_failure, nodes);
  }

  void record(const std::vector<int>& order, double cost, const std::vector<PlanStep>& steps) {
    if (!std::isfinite(cost)) return;
    if (first_sequence_time_ < 0) first_sequence_time_ = elapsed();
    RankedSequence s{order, cost, steps};
    auto before = [](const RankedSequence& a, const RankedSequence& b) {
      return a.cost < b.cost || (a.cost == b.cost && a.order < b.order);
    };
    const double old_limit = limit(), old_best = ranked_.empty() ? kInfinity : ranked_.front().cost;
    ranked_.insert(std::upper_bound(ranked_.begin(), ranked_.end(), s, before), s);
    if (static_cast<int>(ranked_.size()) > settings_.top_k) ranked_.pop_back();
    if (hooks_.bound && (limit() != old_limit || ranked_.front().cost != old_best))
      hooks_.bound(limit(), ranked_.front().cost);
    report_progress();
  }

  // Speculative simulations still out: drop the queued ones, wait for the running ones. A search
  // stopped early also drops what a farm has out at its workers: the plan is not worth their wait.
  void drain(bool stopped_early) {
    in_flight_ -= stopped_early ? dispatcher_.abandon() : dispatcher_.cancel_queued();
    while (in_flight_ > 0) {
      dispatcher_.wait_any();
      --in_flight_;
      ++stats_.simulations_run;
    }
    stats_.simulations_unnecessary = stats_.simulations_run - used_;
  }

  // [s] on the settings' clock (a virtual farm's), else the steady clock.
  double now() const {
    return settings_.clock ? settings_.clock() : std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
  }
  double elapsed() const { return now() - start_; }

  void report_progress() {
    if (!hooks_.progress) return;
    PlanProgress p;
    p.simulated = stats_.simulated;
    p.pruned = stats_.pruned();
    p.in_flight = in_flight_;
    p.full_tree = stats_.full_tree;
    p.best_cost = best();
    p.lower_bound = global_lower_bound();
    p.elapsed = elapsed();
    hooks_.progress(p);
  }

  const Scene& scene_;
  JobDispatcher& dispatcher_;
  const PlannerSettings& settings_;
  const PlannerHooks& hooks_;
  SimilarityCache cache_;
  SimilarityCache warm_start_;                // the preloaded outcomes alone, to count their reuse
  std::set<const Outcome*> warm_start_used_;  // those of them the search took
  SearchStatistics stats_;
  std::vector<TreeNode> tree_;
  std::int64_t tree_nodes_left_out_ = 0;
  std::vector<RankedSequence> ranked_;
  std::optional<PartialPlan> partial_;       // the best dead end so far (dead_end())
  std::map<std::int64_t, Outcome> arrived_;  // outcomes received, not yet consumed
  // Speculation (speculate()): the nodes it may expand next, the jobs it asked for by exact
  // (configuration, active), the nodes it expanded, and its jobs whose subtree the search left.
  struct Candidate {
    double value = 0;  // cost so far + bound, for the cut
    Node node;         // without steps
    bool by_bound = false;  // SpeculationOrder::bound
    // priority_queue's top is the greatest: the node the search would visit first, or with
    // SpeculationOrder::bound the one whose completions may cost least (ties: visiting order).
    bool operator<(const Candidate& o) const {
      if (by_bound && value != o.value) return o.value < value;
      return o.node.visit_key < node.visit_key;
    }
  };
  struct Prefetched {
    std::int64_t job;
    std::vector<int> path;  // the node its outcome gives
  };
  struct Asked {  // where a job sits in the tree, until its outcome arrives
    Node parent;  // without steps
    int active;
  };
  static constexpr std::int64_t kSpeculationPriority = -1000000;  // below any node the search waits on
  // Speculated nodes held at once: each holds up to k outcomes until the search gets there.
  static constexpr std::size_t kMaxSpeculatedNodes = 4096;
  // An outcome with trajectories holds every object's poses at 100 Hz: hundreds of kB.
  static constexpr std::size_t kMaxSpeculatedNodesWithTrajectories = 128;
  static constexpr int kForgetEvery = 64;  // speculated nodes between two clean-ups
  int speculated_since_forgetting_ = 0;
  static constexpr std::size_t kMaxCandidates = 20000;  // each holds a configuration
  std::priority_queue<Candidate> candidates_;
  std::map<std::vector<double>, Prefetched> prefetched_;
  std::map<std::vector<double>, std::vector<int>> speculated_nodes_;  // exact configuration → path
  std::set<std::int64_t> discard_;
  std::map<std::int64_t, Asked> asked_;
  std::int64_t next_job_ = 1;
  std::int64_t in_flight_ = 0;
  std::int64_t used_ = 0;
  double first_sequence_time_ = -1;
  double start_ = 0;
  std::vector<const Frame*> frames_;  // the expansions under way, root first
  double stopped_lower_bound_ = 0;
  double root_bound_ = 0;
  std::map<int, int> rank_;  // object → its position in the root configuration
};

}  // namespace

Planner::Planner(const Scene& scene, JobDispatcher& dispatcher, PlannerSettings settings)
    : scene_(&scene), dispatcher_(&dispatcher), settings_(std::move(settings)) {
  if (settings_.top_k < 1) throw std::invalid_argument("top-k must be at least 1");
}

Plan Planner::plan(const Configuration& root) {
  Search search(*scene_, *dispatcher_, settings_, hooks_);
  for (const Known& k : preloaded_) search.preload(k.configuration, k.active, k.outcome);
  return search.run(root);
}

}  // namespace sda
