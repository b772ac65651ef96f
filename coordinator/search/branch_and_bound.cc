#include "coordinator/search/branch_and_bound.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <set>

#include "coordinator/search/heuristic_orders.h"
#include "coordinator/search/job_book.h"
#include "coordinator/search/search_node.h"
#include "coordinator/search/search_record.h"
#include "coordinator/search/search_statistics.h"
#include "coordinator/search/similarity_cache.h"
#include "coordinator/search/speculation.h"

namespace sda {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// [s] how long a wait for outcomes lasts before the termination condition is checked again:
// a farm with no worker must still stop at its time limit or on a signal.
constexpr double kTerminationCheck = 0.1;
constexpr std::int64_t kSpeculationPriority = -1000000;  // below any node the search waits on
// Speculated nodes held at once: each holds up to k outcomes until the search gets there. An
// outcome with trajectories holds every object's poses at 100 Hz: hundreds of kB.
constexpr std::size_t kMaxSpeculatedNodes = 4096;
constexpr std::size_t kMaxSpeculatedNodesWithTrajectories = 128;
using Clock = std::chrono::steady_clock;

// Every recursive step returns whether the search goes on: false once it has stopped (gap,
// time limit, interrupt), with the status in stop_, so that it unwinds without throwing.
class Search {
 public:
  Search(const Scene& scene, JobDispatcher& dispatcher, const PlannerSettings& settings, const PlannerHooks& hooks)
      : scene_(scene),
        settings_(settings),
        hooks_(hooks),
        cache_(settings.tolerance),
        jobs_(dispatcher),
        speculation_(settings.speculation,
                     settings.record_trajectories ? kMaxSpeculatedNodesWithTrajectories : kMaxSpeculatedNodes,
                     settings.use_cache ? std::optional(settings.tolerance) : std::nullopt),
        record_(settings.max_tree_nodes, stats_) {}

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
    SearchNode node;
    node.configuration = root;
    if (n == 1) {
      record({root.objects[0]}, 0, {last_step(root.objects[0])});
    } else if (n > 1) {
      expand(node);
    }
    const PlanStatus status = stop_.value_or(PlanStatus::optimal);
    jobs_.drain(status == PlanStatus::interrupted || status == PlanStatus::time_limit);
    stats_.simulations_run = jobs_.run();
    stats_.simulations_unnecessary = jobs_.run() - jobs_.used();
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
    plan.tree = record_.take_tree();
    plan.tree_nodes_left_out = record_.left_out();
    plan.wall_time = elapsed();
    plan.time_to_first_sequence = improvements_.empty() ? -1 : improvements_.front().first;
    plan.improvements = improvements_;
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
  // What the budget of a removal from `node` counts from (budget = limit − offset, on a farm too
  // as the limit changes): the cost so far plus the bound below it, loosened by half a grid step,
  // so that it stops only simulations whose rounded cost is cut, and by a slack, so that no sum's
  // rounding stops a simulation whose cost ties with the K-th best (wall8's orders of the same
  // cartons differ in the last bit): a stop that does not cut is simulated again without a budget.
  double budget_offset(const SearchNode& node) const {
    const double offset = node.cost + lower_bound(node.configuration.objects.size() - 1);
    return offset - settings_.resolution / 2 - 1e-9 * (1 + std::abs(offset));
  }

  // Expands a node: asks for every child's outcome, then visits the children in order.
  bool expand(const SearchNode& node) {
    const std::size_t k = node.configuration.objects.size();
    std::vector<SearchChild> children;
    for (int object : node.configuration.objects) {
      SearchChild c;
      c.active = object;
      children.push_back(std::move(c));
    }
    // The cache and speculation answer what they can; the rest is asked for as simulators
    // are free (ask_while_idle), so that one or two of them are not kept on siblings the
    // search may never need while it goes down.
    for (SearchChild& c : children) answer_known(node, c);
    speculation_.expanding(node.configuration, node.removed);

    std::vector<SearchChild*> order;
    for (SearchChild& c : children) order.push_back(&c);
    if (settings_.mode == SearchMode::best && settings_.gap > 0) order_by_rule_of_thumb(node, order);
    // On the stack from here, so that speculation while its children are awaited knows them open.
    Frame frame{&node, k, &order, 0};
    const FrameOnStack on_stack(frames_, frame);
    ask_while_idle();
    if (settings_.mode == SearchMode::best) {
      for (const SearchChild& c : children)
        if (c.have) propose(node, c.active, c.outcome);
    }
    for (std::size_t i = 0; i < order.size(); ++i) {
      frame.current = i;
      if (stopping()) return false;
      if (cut(node.cost + lower_bound(k))) {
        // Everything left of this node is cut: each remaining child and its subtree.
        for (std::size_t j = i; j < order.size(); ++j) {
          reached(node, order[j]->active, "bound",
                  order[j]->have ? step_cost(node.configuration, order[j]->outcome) : kInfinity);
          if (order[j]->have && !order[j]->from_cache)
            ++stats_.simulated, record_.pruned(node.under_reused, full_tree_size(k - 1) - 1, "bound");
          else
            record_.pruned(node.under_reused, full_tree_size(k - 1), "bound");
          if (!order[j]->have && order[j]->job >= 0) jobs_.discard(order[j]->job);
        }
        return true;
      }
      if (settings_.mode == SearchMode::best && !bring_forward_cheapest(node, order, i)) return false;
      SearchChild& c = *order[i];
      if (!obtain(node, c) || !visit(node, c)) return false;
    }
    if (std::all_of(order.begin(), order.end(),
                    [](const SearchChild* c) { return has_infinite_cost(c->outcome.status); }))
      dead_end(node, order);
    return true;
  }

  // Mode best visits the children cheapest first, equal costs in object order. Brings the next
  // one to order[i]: the children from i on are obtained in their order (the object order)
  // only until the cheapest so far costs no more than any child still out can (the least a
  // step costs): the search goes down there without waiting for the rest, which may then be
  // cut by what it finds. That is the order sorting every child would give. With a gap, a step
  // within that fraction of the least is close enough, and the children come in the rule of
  // thumb's order: the first sequences are then within the gap of the bound, and the gap test
  // on the global bound decides the stop.
  bool bring_forward_cheapest(const SearchNode& node, std::vector<SearchChild*>& order, std::size_t i) {
    const std::size_t k = node.configuration.objects.size();
    const double enough = (lower_bound(k) - lower_bound(k - 1)) * (1 + settings_.gap);
    std::size_t cheapest = i;
    for (std::size_t j = i; j < order.size(); ++j) {
      if (!obtain(node, *order[j])) return false;
      if (step_cost(node.configuration, order[j]->outcome) < step_cost(node.configuration, order[cheapest]->outcome))
        cheapest = j;
      if (step_cost(node.configuration, order[cheapest]->outcome) <= enough) break;
    }
    std::rotate(order.begin() + static_cast<std::ptrdiff_t>(i), order.begin() + static_cast<std::ptrdiff_t>(cheapest),
                order.begin() + static_cast<std::ptrdiff_t>(cheapest) + 1);
    return true;
  }

  // With a gap, the children are asked for and looked at in the order of a robot's rule of
  // thumb (the front row first, highest first: heuristic_orders.h), so that a child close
  // enough to the least a step costs comes early: block20's object order starts with its back
  // row, whose every removal is blocked, four grasps each, while the front row stands. Without
  // a scene that describes the objects (a synthetic simulator's), the object order.
  void order_by_rule_of_thumb(const SearchNode& node, std::vector<SearchChild*>& order) const {
    for (int object : node.configuration.objects)
      if (object < 0 || static_cast<std::size_t>(object) >= scene_.objects.size()) return;
    std::map<int, std::size_t> place;
    for (int object : front_first_order(scene_, node.configuration)) place.emplace(object, place.size());
    std::stable_sort(order.begin(), order.end(),
                     [&](const SearchChild* a, const SearchChild* b) { return place[a->active] < place[b->active]; });
  }

  // A node none of whose removals can be done: the end of a partial plan. The longest is kept,
  // then the cheapest, then the least by object indices, so that any number of simulators
  // keeps the same one.
  void dead_end(const SearchNode& node, const std::vector<SearchChild*>& children) {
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
      for (const SearchChild* c : children)
        if (c->active == object) p.left.push_back({object, c->outcome.status, c->outcome.message});
    partial_ = std::move(p);
  }

  // A step's cost, on the grid. A volume cost of a step with passive objects stays at least 1,
  // and one that drops d objects at least d more, which the lower bound counts on, whatever the
  // resolution and whatever statistic over samples made it.
  // With an event cost, each event of an ok step (counted against `before`, the configuration it
  // was simulated from) adds its price.
  double step_cost(const Configuration& before, const Outcome& o) const {
    const double c = ranking_cost(settings_, before, o);
    const double q = on_grid(c);
    if (!is_volume_cost(settings_.cost) || has_infinite_cost(o.status)) return q;
    const double least = (o.child.objects.empty() ? 0.0 : 1.0) + static_cast<double>(o.dropped.size());
    return c >= 1 || !o.dropped.empty() ? std::max(q, least) : q;
  }

  // A node being expanded, for the global lower bound: its children in visiting order, of which
  // `current` is being visited and those after it are still open.
  struct Frame {
    const SearchNode* node;
    std::size_t k;
    const std::vector<SearchChild*>* order;
    std::size_t current;
  };
  // Pushes a frame for the scope of one expansion, popped on every way out.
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
        const SearchChild& c = *(*frame.order)[j];
        if (c.have && has_infinite_cost(c.outcome.status)) continue;
        const double value =
            c.have ? frame.node->cost + step_cost(frame.node->configuration, c.outcome) + lower_bound_below(c.outcome)
                   : frame.node->cost + lower_bound(frame.k);
        bound = std::min(bound, value);
      }
    }
    return bound;
  }

  // Whether the search stops here: once the settings' termination condition holds, it says so
  // from then on, and the lower bound at that moment is the plan's.
  bool stopping() {
    if (stop_) return true;
    if (settings_.interrupt && settings_.interrupt->load()) {
      stop_ = PlanStatus::interrupted;
    } else if (elapsed() >= settings_.time_limit) {
      stop_ = PlanStatus::time_limit;
    } else if (settings_.gap > 0 && !ranked_.empty()) {
      const double bound = global_lower_bound();
      if (best() - bound <= settings_.gap * best()) stop_ = PlanStatus::gap_reached;
    }
    if (stop_) stopped_lower_bound_ = global_lower_bound();
    return stop_.has_value();
  }

  // Finds the child's outcome in the cache, or the job speculation asked for it; false when
  // neither has it.
  bool answer_known(const SearchNode& node, SearchChild& c) {
    if (take_from_cache(node, c)) return true;
    if (const std::int64_t job = speculation_.take(exact_key(node.configuration, c.active)); job >= 0) {
      c.job = job;  // already asked for while a simulator was idle
      c.speculative = true;
      return true;
    }
    return false;
  }

  // Finds the child's outcome in the cache or speculation's jobs, or asks for its simulation.
  void request(const SearchNode& node, SearchChild& c) {
    if (!answer_known(node, c))
      submit(node, c, static_cast<std::int64_t>(node.removed.size()));  // deeper first; siblings in order
  }

  // Asks, while simulators are free, for the open children not asked for yet: the deepest
  // expansion's first, each in visiting order, before any speculation.
  void ask_while_idle() {
    for (std::size_t f = frames_.size(); f-- > 0 && jobs_.lanes_idle();) {
      const Frame& frame = *frames_[f];
      for (std::size_t j = frame.current; j < frame.order->size() && jobs_.lanes_idle(); ++j) {
        SearchChild& c = *(*frame.order)[j];
        if (!c.have && c.job < 0) request(*frame.node, c);
      }
    }
  }

  // budget < 0: the current limit's; otherwise that budget, and no later bound may stop it.
  void submit(const SearchNode& node, SearchChild& c, std::int64_t priority, double budget = -1) {
    Job job = removal_job(settings_, node.configuration, c.active);
    job.budget_offset = budget_offset(node);  // the farm's live budgets too
    job.budget = budget >= 0 ? budget : limit() - job.budget_offset;
    job.live_bounds = budget < 0;
    job.record_trajectories = settings_.record_trajectories;
    job.sampling = settings_.sampling;
    job.priority = priority;
    c.job = jobs_.submit(std::move(job));
    if (settings_.mode != SearchMode::best) return;
    speculation_.place(c.job, place_of(node), c.active);
    propose_predicted(node, c.active);
  }

  // Speculation. While a simulator would idle, ask for the children of the node known but not
  // yet expanded that comes first in the speculation order, unless the bound already cuts it.
  // Candidates come from every outcome that arrives, speculative ones included, so speculation
  // runs as far ahead as the idle simulators allow. Its jobs come after any the search waits
  // on; the search consumes them (or not) only when it gets there, so the plan is unchanged.
  // Returns false when there is nothing to speculate on.
  bool speculate() {
    const auto cut_value = [this](double value) { return cut(value); };
    const auto still_open = [this](const std::vector<int>& path) { return open(path); };
    while (std::optional<SearchNode> next =
               speculation_.next(cut_value, still_open, [this](std::int64_t job) { jobs_.discard(job); })) {
      bool submitted = false;
      for (int object : next->configuration.objects) {
        if (settings_.use_cache) {
          if (const Outcome* hit = cache_.find(next->configuration, object)) {
            propose(*next, object, *hit);
            continue;
          }
        }
        std::vector<double> job_key = exact_key(next->configuration, object);
        if (speculation_.asked_for(job_key)) continue;
        // A predicted node's place in the visiting order is a guess: it neither skips nor is skipped.
        if (next->guesses.empty() && speculation_.similar_asked_before(next->configuration, object, next->visit_key))
          continue;
        SearchChild g;
        g.active = object;
        submit(*next, g, kSpeculationPriority);  // among equals first asked, first run: visiting order
        std::vector<int> path = next->removed;
        path.push_back(object);
        speculation_.asked(std::move(job_key), g.job, std::move(path));
        submitted = true;
      }
      if (submitted) return true;
    }
    return false;
  }

  // A node without its steps (their outcomes), for speculation to remember.
  static SearchNode place_of(const SearchNode& node) {
    SearchNode place;
    place.configuration = node.configuration;
    place.cost = node.cost;
    place.removed = node.removed;
    place.visit_key = node.visit_key;
    place.guesses = node.guesses;
    return place;
  }

  // A node the search may expand: the child that removing `active` from `parent` gives.
  void propose(const SearchNode& parent, int active, const Outcome& outcome) {
    if (settings_.mode != SearchMode::best || outcome.status != OutcomeStatus::ok) return;
    if (outcome.child.objects.size() < 2) return;  // one object left or none: nothing to simulate below it
    if (settings_.horizon > 0 && static_cast<int>(parent.removed.size()) + 1 >= settings_.horizon) return;
    SearchNode node;
    node.configuration = child_of(parent.configuration, active, outcome);
    node.cost = on_grid(parent.cost + step_cost(parent.configuration, outcome));
    node.guesses = parent.guesses;
    node.removed = parent.removed;
    node.removed.push_back(active);
    node.visit_key = parent.visit_key;
    node.visit_key.emplace_back(step_cost(parent.configuration, outcome), rank_[active]);
    const double value = node.cost + lower_bound_below(outcome);
    offer(std::move(node), value);
  }

  // Hands speculation a node worth `value`, with the search's cut and what it has left open.
  void offer(SearchNode node, double value) {
    speculation_.propose(
        std::move(node), value, [this](double v) { return cut(v); },
        [this](const std::vector<int>& path) { return open(path); });
  }

  // A node speculation may expand before the outcome that gives it is back: the child that
  // removing `active` from `parent` gives if the removal disturbs nothing (child_of), at the
  // least a step can cost. Refuted when the outcome arrives and says otherwise (on_arrival).
  void propose_predicted(const SearchNode& parent, int active) {
    const std::size_t k = parent.configuration.objects.size();
    if (!settings_.predict_children || settings_.mode != SearchMode::best || k < 3) return;
    if (settings_.horizon > 0 && static_cast<int>(parent.removed.size()) + 1 >= settings_.horizon) return;
    const double least = lower_bound(k) - lower_bound(k - 1);
    SearchNode node;
    node.configuration = without(parent.configuration, active);
    node.cost = on_grid(parent.cost + least);
    node.removed = parent.removed;
    node.removed.push_back(active);
    node.visit_key = parent.visit_key;
    node.visit_key.emplace_back(least, rank_[active]);
    node.guesses = parent.guesses;
    node.guesses.push_back(exact_key(parent.configuration, active));
    // Ranked as if the step cost what the path's steps did on average, not the least a step can:
    // else every predicted node outranks every known one, and the guesses crowd out the nodes a
    // proof needs. Its jobs' budgets count from the least (node.cost), so none stops too early.
    const double guessed = parent.removed.empty() ? least : std::max(least, parent.cost / parent.removed.size());
    offer(std::move(node), parent.cost + guessed + lower_bound(k - 1));
  }

  // The configuration removing `active` from `parent` leaves (PlannerSettings::predict_children):
  // the parent's without the removed object, to the bit, when the outcome moved nothing beyond
  // the similarity tolerance; else the poses the simulation ended with.
  Configuration child_of(const Configuration& parent, int active, const Outcome& outcome) const {
    if (settings_.predict_children && disturbed_nothing(parent, active, outcome)) return without(parent, active);
    return outcome.child;
  }
  bool disturbed_nothing(const Configuration& parent, int active, const Outcome& outcome) const {
    return outcome.status == OutcomeStatus::ok && similar(without(parent, active), outcome.child, settings_.tolerance);
  }

  // Whether the search has still to visit the node at `path`: below an expansion under way, at
  // or after the child it is visiting.
  bool open(const std::vector<int>& path) const {
    for (std::size_t f = frames_.size(); f-- > 0;) {
      const Frame& frame = *frames_[f];
      const std::vector<int>& at = frame.node->removed;
      if (at.size() >= path.size() || !std::equal(at.begin(), at.end(), path.begin())) continue;
      const int next = path[at.size()];
      for (std::size_t j = frame.current; j < frame.order->size(); ++j)
        if ((*frame.order)[j]->active == next) return true;
      return false;
    }
    return false;
  }

  bool take_from_cache(const SearchNode& node, SearchChild& c) {
    if (!settings_.use_cache) return false;
    const Outcome* hit = cache_.find(node.configuration, c.active);
    if (!hit) return false;
    // A simulation stopped early only proves a lower bound: good enough only if it still cuts.
    if (hit->status == OutcomeStatus::exceeds_budget &&
        !cut(node.cost + step_cost(node.configuration, *hit) + lower_bound_below(*hit)))
      return false;
    c.outcome = *hit;
    c.have = c.from_cache = true;
    // Entries never change once preloaded, so their addresses name them.
    if (const Outcome* logged = warm_start_.find(node.configuration, c.active)) warm_start_used_.insert(logged);
    return true;
  }

  // The child's outcome, from the cache or its simulation; false if the search stopped first.
  bool obtain(const SearchNode& node, SearchChild& c) {
    if (c.have) return true;
    // Outcomes consumed since the request may now answer it: prefer them, as one simulator would.
    if (take_from_cache(node, c)) return true;  // the job asked for, if any, was unnecessary
    if (c.job < 0) request(node, c);
    std::optional<Outcome> arrived = wait_for(c.job);
    if (!arrived) return false;
    c.outcome = std::move(*arrived);
    c.have = true;
    const double budget = limit() - budget_offset(node);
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
      if (cut(node.cost + step_cost(node.configuration, stopped) + lower_bound_below(stopped)))
        c.outcome = std::move(stopped);
    }
    if (c.outcome.status == OutcomeStatus::exceeds_budget &&
        !cut(node.cost + step_cost(node.configuration, c.outcome) + lower_bound_below(c.outcome))) {
      // The budget was passed by less than the rounding of the sums that test the cut (ties:
      // every step costing 1.0000). Never act on a bound that does not cut: simulate it to the
      // end, without a budget and deaf to the farm's live bounds, so that asking again cannot
      // give the same answer again (a worker applying the live bound did, and a budget-stopped
      // step, with its half-simulated child, got into a farm's best sequence).
      submit(node, c, static_cast<std::int64_t>(node.removed.size()), kInfinity);
      jobs_.untake();  // the budgeted answer is not used
      arrived = wait_for(c.job);
      if (!arrived) return false;
      c.outcome = std::move(*arrived);
    }
    count_grasps(c.outcome);
    if (settings_.use_cache) cache_.store(node.configuration, c.active, c.outcome);
    if (hooks_.outcome) hooks_.outcome(node.configuration, c.active, c.outcome);
    return true;
  }

  void count_grasps(const Outcome& o) {
    stats_.simulation_wall_time += o.stats.wall_time;
    if (o.attempts.empty()) return;
    ++stats_.fallbacks;
    stats_.grasps_given_up += static_cast<std::int64_t>(o.attempts.size());
    for (const GraspAttempt& a : o.attempts) stats_.given_up_wall_time += a.wall_time;
  }

  // The outcome of `job` once it arrives, speculating while simulators would idle; empty if the
  // search stopped (time limit, interrupt) first.
  std::optional<Outcome> wait_for(std::int64_t job) {
    while (!jobs_.arrived(job)) {
      if (((settings_.interrupt && settings_.interrupt->load()) || elapsed() >= settings_.time_limit) && stopping())
        return std::nullopt;
      ask_while_idle();
      while (jobs_.lanes_idle() && speculate()) {
      }
      // With the lanes filled: the jobs in flight are those the simulators hold while it waits
      // (a farm's heartbeat says so), not the fewer left just after an arrival.
      report_progress();
      const auto on_arrival = [this](const Outcome& o) {
        auto placed = speculation_.arrived(o.job_id);
        if (!placed) return;
        const auto& [parent, active] = *placed;
        if (settings_.predict_children && !disturbed_nothing(parent.configuration, active, o))
          speculation_.refute(exact_key(parent.configuration, active));
        propose(parent, active, o);
      };
      if (!jobs_.receive(kTerminationCheck, on_arrival)) continue;  // nothing yet: check termination again
      // Take in everything already there before speculating on any of it: each lane freed while
      // the rest waited went to the best node known then, and the search's own next requests
      // found every lane taken (one job time lost per level of block12's first sequence).
      while (jobs_.receive(0, on_arrival)) {
      }
    }
    return jobs_.take(job);
  }

  bool visit(const SearchNode& node, const SearchChild& c) {
    const std::size_t k = node.configuration.objects.size();
    const bool reused = node.under_reused || c.from_cache;
    if (c.from_cache)
      ++stats_.known_subtree;
    else
      ++stats_.simulated;
    const std::int64_t below = full_tree_size(k - 1) - 1;
    const double step = step_cost(node.configuration, c.outcome);
    if (has_infinite_cost(c.outcome.status)) {
      reached(node, c.active, reused ? "cached" : std::string(to_string(c.outcome.status)), step);
      record_.pruned(reused, below, to_string(c.outcome.status));
      return true;
    }
    if (cut(node.cost + step + lower_bound_below(c.outcome))) {
      reached(node, c.active, "bound", step);
      record_.pruned(reused, below, "bound");
      return true;
    }
    // Significant movement among the nodes the search keeps. A node the bound cuts may have been
    // stopped at its budget or, asked ahead of the search, run to its end: its cost says how far
    // the simulation went, which depends on the timing of a farm, not on the plan.
    if (!c.from_cache && step > settings_.threshold) ++stats_.significant;
    // Objects that fell out take their subtrees with them: those orders do not exist.
    const std::size_t left = c.outcome.child.objects.size();
    if (left + 1 < k)
      record_.pruned(reused, below - std::max<std::int64_t>(0, full_tree_size(static_cast<int>(left)) - 1),
                     "out_of_workspace");
    reached(node, c.active, reused ? "cached" : "simulated", step);
    SearchNode child = node;
    child.under_reused = reused;
    child.configuration = child_of(node.configuration, c.active, c.outcome);
    child.cost = on_grid(node.cost + step);
    child.removed.push_back(c.active);
    child.visit_key.emplace_back(step, rank_[c.active]);
    child.steps.push_back({c.active, step, true, c.outcome});
    if (left == 0) {  // the rest fell out with it
      record(child.removed, child.cost, child.steps);
    } else if (at_horizon(child) && left > 1) {  // a lookahead's leaf: the rest at its bound
      record_.pruned(reused, full_tree_size(static_cast<int>(left)) - 1, "horizon");
      record(child.removed, child.cost + lower_bound(left), child.steps);
    } else if (left == 1) {
      const int last = child.configuration.objects.front();
      child.removed.push_back(last);
      child.steps.push_back(last_step(last));
      record_.reached(child.removed, "last", 0.0);
      record(child.removed, child.cost, child.steps);
    } else {
      return expand(child);
    }
    return true;
  }

  bool at_horizon(const SearchNode& node) const {
    return settings_.horizon > 0 && static_cast<int>(node.removed.size()) >= settings_.horizon;
  }

  void reached(const SearchNode& parent, int active, const std::string& outcome, double cost) {
    std::vector<int> path = parent.removed;
    path.push_back(active);
    record_.reached(std::move(path), outcome, cost);
  }

  PlanStep last_step(int object) const {
    PlanStep s;
    s.object = object;
    s.simulated = false;  // nothing is left to disturb: cost 0 (docs/costs.md)
    return s;
  }

  void record(const std::vector<int>& order, double cost, const std::vector<PlanStep>& steps) {
    if (!std::isfinite(cost)) return;
    RankedSequence s{order, cost, steps};
    auto before = [](const RankedSequence& a, const RankedSequence& b) {
      return a.cost < b.cost || (a.cost == b.cost && a.order < b.order);
    };
    const double old_limit = limit(), old_best = ranked_.empty() ? kInfinity : ranked_.front().cost;
    ranked_.insert(std::upper_bound(ranked_.begin(), ranked_.end(), s, before), s);
    if (static_cast<int>(ranked_.size()) > settings_.top_k) ranked_.pop_back();
    if (ranked_.front().cost < old_best) improvements_.emplace_back(elapsed(), ranked_.front().cost);
    if (hooks_.bound && (limit() != old_limit || ranked_.front().cost != old_best))
      hooks_.bound(limit(), ranked_.front().cost);
    report_progress();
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
    p.in_flight = jobs_.in_flight();
    p.full_tree = stats_.full_tree;
    p.best_cost = best();
    p.lower_bound = global_lower_bound();
    p.elapsed = elapsed();
    hooks_.progress(p);
  }

  const Scene& scene_;  // for the rule of thumb alone; a synthetic simulator's is empty
  const PlannerSettings& settings_;
  const PlannerHooks& hooks_;
  SimilarityCache cache_;
  SimilarityCache warm_start_;                // the preloaded outcomes alone, to count their reuse
  std::set<const Outcome*> warm_start_used_;  // those of them the search took
  SearchStatistics stats_;
  JobBook jobs_;
  Speculation speculation_;
  SearchRecord record_;
  std::vector<RankedSequence> ranked_;
  std::optional<PartialPlan> partial_;                   // the best dead end so far (dead_end())
  std::optional<PlanStatus> stop_;                       // why the search stopped, once it has
  std::vector<std::pair<double, double>> improvements_;  // Plan::improvements
  double start_ = 0;
  std::vector<const Frame*> frames_;  // the expansions under way, root first
  double stopped_lower_bound_ = 0;
  double root_bound_ = 0;
  std::map<int, int> rank_;  // object → its position in the root configuration
};

}  // namespace

std::vector<double> exact_key(const Configuration& configuration, int active) {
  std::vector<double> key{static_cast<double>(active)};
  append_exact(key, configuration);
  return key;
}

Plan branch_and_bound(const Scene& scene, JobDispatcher& dispatcher, const PlannerSettings& settings,
                      const PlannerHooks& hooks, const std::vector<KnownOutcome>& preloaded,
                      const Configuration& root) {
  Search search(scene, dispatcher, settings, hooks);
  for (const KnownOutcome& k : preloaded) search.preload(k.configuration, k.active, k.outcome);
  return search.run(root);
}

}  // namespace sda
