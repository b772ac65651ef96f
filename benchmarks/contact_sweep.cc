// What a contact model costs and what it gets right: the textbook cases of
// docs/physics-validation.md (each against its mechanics and its aim) and the wall time of
// removals, for one engine with some settings changed from the defaults. One line per call, so
// that scripts/bench-contact can put several settings side by side.
//   contact_sweep [--engine simbody|mujoco] [--set NAME=VALUE]... [--removal SCENE:OBJECT]...
//                 [--no-mechanics] [--repeat N]
// NAME is a report name of the settings (e.g. foundation_stiffness_pa); SCENE a scene file, or
// containerN for the worker benchmark's container of N objects (its top carton removed).
#include <boost/program_options.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "benchmarks/container_scene.h"
#include "common/scene/scene_loader.h"
#include "common/search/perceived_configuration.h"
#include "worker/engines/engines.h"
#include "worker/engines/physics_validation.h"

namespace po = boost::program_options;

namespace {

constexpr double kDeg = M_PI / 180;

// Wall time [s] of one removal, the median of `repeat`, with its status and steps.
struct Timed {
  double wall = 0;
  std::int64_t steps = 0;
  std::string status;
};

Timed time_removal(sda::EngineKind engine, const sda::SimulationSettings& settings, const std::string& spec,
                   int repeat) {
  const auto colon = spec.rfind(':');
  const std::string size = spec.rfind("container", 0) == 0 ? spec.substr(9) : "";
  const bool built_in = colon == std::string::npos && !size.empty() && size.size() <= 2 &&
                        size.find_first_not_of("0123456789") == std::string::npos && std::stoi(size) >= 2;
  if (!built_in && colon == std::string::npos)
    throw std::invalid_argument("--removal " + spec + ": expected SCENE:OBJECT, or containerN with N from 2 to 99");
  const sda::Scene scene = built_in ? sda::parse_scene(sda::container_scene(std::stoi(size)), spec, ".")
                                    : sda::load_scene(spec.substr(0, colon));
  const std::string object = built_in ? "carton1" : spec.substr(colon + 1);
  const int active = scene.object_index(object);
  if (active < 0) throw std::invalid_argument("--removal " + spec + ": the scene has no object '" + object + "'");
  const auto simulator = sda::make_simulator(engine, scene, settings);
  const sda::Outcome settled = simulator->settle(sda::perceived_configuration(scene));
  if (settled.status != sda::OutcomeStatus::ok)
    throw std::runtime_error("--removal " + spec + ": the scene does not come to rest: " + settled.message);
  sda::Job job;
  job.configuration = settled.child;
  job.active = active;
  job.engine = engine;
  std::vector<double> walls;
  Timed t;
  for (int i = 0; i < repeat; ++i) {
    const auto start = std::chrono::steady_clock::now();
    const sda::Outcome out = simulator->simulate(job);
    walls.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    t.steps = out.stats.steps;
    t.status = std::string(sda::to_string(out.status));
  }
  std::sort(walls.begin(), walls.end());
  t.wall = walls[walls.size() / 2];
  return t;
}

// A figure and whether it meets its aim, as one cell.
std::string cell(double value, double target, double tolerance, const char* format) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return std::string(text) + (std::abs(value - target) <= tolerance ? " ✓" : " ✗");
}

}  // namespace

int main(int argc, char** argv) {
  std::string engine_name = "simbody";
  std::vector<std::string> sets, removals;
  bool no_mechanics = false;
  int repeat = 1;
  po::options_description options("contact_sweep");
  options.add_options()("help,h", "print this help")("engine", po::value(&engine_name), "simbody or mujoco")(
      "set", po::value(&sets), "NAME=VALUE: a simulation setting by its report name (repeatable)")(
      "removal", po::value(&removals), "SCENE:OBJECT or containerN: time this removal (repeatable)")(
      "no-mechanics", po::bool_switch(&no_mechanics), "skip the textbook cases")(
      "repeat", po::value(&repeat), "time each removal this many times, report the median");
  try {
    po::variables_map vm;
    po::store(po::parse_command_line(argc, argv, options), vm);
    po::notify(vm);
    if (vm.count("help")) {
      std::cout << options << "\n";
      return 0;
    }
    const auto engine = sda::parse_engine_kind(engine_name);
    if (!engine) throw std::invalid_argument("--engine " + engine_name + ": expected simbody or mujoco");
    if (repeat < 1 || repeat > 100) throw std::invalid_argument("--repeat must be 1 to 100");
    sda::SimulationSettings settings;
    for (const auto& s : sets) sda::apply_setting(settings, s);

    std::string line = "| " + engine_name + " | " + (sets.empty() ? std::string("defaults") : "");
    for (std::size_t i = 0; i < sets.size(); ++i) line += (i ? ", " : "") + sets[i];
    if (!no_mechanics) {
      // Each figure in a variable first: the operands of one + may be evaluated in any order.
      const auto start = std::chrono::steady_clock::now();
      const sda::StackSlip slip = sda::stack_slip_on_incline(*engine, settings);
      const double worst = std::max({slip.middle_on_bottom, slip.top_on_middle, slip.bottom});
      const double sliding = sda::sliding_onset(*engine, settings) / kDeg;
      const double box = sda::box_tipping_angle(*engine, settings) / kDeg;
      const double can = sda::can_tipping_angle(*engine, settings) / kDeg;
      const double overhang = sda::overhang_at_toppling(*engine, settings);
      const double landing = sda::landing_time(*engine, settings);
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      char text[32];
      std::snprintf(text, sizeof text, "%.1f s", wall);
      line += " | " + cell(sliding, std::atan(0.6) / kDeg, 1.5, "%.2f°") + " | " +
              cell(box, std::atan(1.0 / 3) / kDeg, 2, "%.2f°") + " | " +
              cell(can, std::atan(0.08 / 0.12) / kDeg, 2, "%.2f°") + " | " + cell(overhang, 0.5, 0.02, "%.3f") + " | " +
              cell(landing, std::sqrt(1 / 9.81), 0.005, "%.4f s") + " | " + cell(worst * 1000, 0, 1, "%.2f mm") +
              " | " + text;
    }
    for (const auto& r : removals) {
      const Timed t = time_removal(*engine, settings, r, repeat);
      char text[128];
      std::snprintf(text, sizeof text, " | %.3f s, %lld steps, %s", t.wall, static_cast<long long>(t.steps),
                    t.status.c_str());
      line += text;
    }
    std::cout << line << " |\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "contact_sweep: " << e.what() << "\n";
    return 2;
  }
}
