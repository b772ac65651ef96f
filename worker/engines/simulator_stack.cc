#include "worker/engines/simulator_stack.h"

#include "common/search/sampling_simulator.h"
#include "worker/engines/both_engines.h"
#include "worker/engines/engines.h"

namespace sda {
namespace {

// Locality for the jobs that ask for it; the others straight to the engine.
class LocalWhenAsked final : public Simulator {
 public:
  LocalWhenAsked(const Simulator& engine, const LocalSimulator& local) : engine_(engine), local_(local) {}
  Outcome simulate(const Job& job) const override { return job.local ? local_.simulate(job) : engine_.simulate(job); }
  Outcome settle(const Configuration& configuration) const override { return engine_.settle(configuration); }

 private:
  const Simulator& engine_;
  const LocalSimulator& local_;
};

}  // namespace

SimulatorStack::SimulatorStack(const Scene& scene, EngineChoice engine, double both_threshold,
                               SimulationSettings settings)
    : engine_(engine), engine_simulator_(make_simulator(jobs_engine(engine), scene, settings)) {
  if (engine == EngineChoice::both)
    both_ = std::make_unique<BothEnginesSimulator>(scene, engine_simulator_->settings(), both_threshold);
  const Simulator& physics = both_ ? static_cast<const Simulator&>(*both_) : *engine_simulator_;
  local_ = std::make_unique<LocalSimulator>(scene, physics, engine_simulator_->settings());
  sampling_ = std::make_unique<SamplingSimulator>(std::make_unique<LocalWhenAsked>(physics, *local_));
}

SimulatorStack::~SimulatorStack() = default;

Outcome SimulatorStack::simulate(const Job& job) const { return sampling_->simulate(job); }

Outcome SimulatorStack::settle(const Configuration& configuration) const {
  return engine_simulator_->settle(configuration);
}

const Simulator& SimulatorStack::reference() const { return *engine_simulator_; }

const SimulationSettings& SimulatorStack::settings() const { return engine_simulator_->settings(); }

}  // namespace sda
