#include "run/simulation.hpp"

#include <chrono>

namespace millsim {

SimulationResult simulate(const MillModel& model, const SimulationHooks& hooks) {
  const auto start = std::chrono::steady_clock::now();
  Engine engine(model.setup);
  SimulationResult result;
  run_mill(
      engine, model.schedule, hooks.progress,
      [&](const RevolutionRecord& r) {
        result.revolutions.push_back(r);
        if (hooks.revolution) hooks.revolution(r);
      },
      hooks.timed);
  result.power = power_figures(result.revolutions);
  result.timing = {engine.steps(), engine.time(),
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()};
  return result;
}

} // namespace millsim
