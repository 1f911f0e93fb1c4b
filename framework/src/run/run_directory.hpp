// What a run writes into its output directory around simulate(): the lock, power.csv row by
// row, the observers' files, checkpoints and summary.json. `millsim run --output DIR` and the
// Python module's millsim.run(scene, output=DIR) both use it, so their files are the same.
#pragma once

#include "output/observer_set.hpp"
#include "output/output_lock.hpp"
#include "output/power_csv.hpp"
#include "run/simulation.hpp"

#include <toml++/toml.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace millsim {

class RunDirectory {
public:
  // Locks `dir` (a second run into it refuses), removes a stale summary.json, starts
  // power.csv and the observers the scene's [output] switches on. With `resume`, reads
  // DIR/checkpoint.bin when there is one.
  RunDirectory(std::filesystem::path dir, const SceneSpec& scene, const MillModel& model,
               bool resume);

  // The encoded checkpoint to continue from; empty when starting from the beginning.
  const std::optional<std::string>& resume_from() const { return resume_from_; }
  const std::filesystem::path& checkpoint_file() const { return checkpoint_file_; }

  // Adds to `hooks` what the directory needs: each revolution's row of power.csv, the
  // observers' files after each measured revolution, checkpoints every `checkpoint_every`
  // revolutions. The hooks' own `revolution` and `resumed` are called after the directory's.
  void attach(SimulationHooks& hooks, int checkpoint_every);

  // The mean power of the revolutions measured so far [kW].
  double running_kw() const { return running_kw_; }

  // Writes summary.json ("complete": false for a run stopped early) and removes the
  // checkpoint of a complete run. Returns the summary.
  toml::table finish(const SimulationResult& result);

  // The observers' file names, for the terminal.
  std::vector<std::string> observer_files() const;

private:
  void record(const RevolutionRecord& r);

  std::filesystem::path dir_;
  std::filesystem::path checkpoint_file_;
  const SceneSpec& scene_;
  const MillModel& model_;
  std::optional<std::string> resume_from_; // read before the lock, as the CLI always did
  OutputLock lock_;
  PowerCsv csv_;
  std::optional<observe::ObserverSet> observers_;
  std::vector<RevolutionRecord> so_far_;
  double running_kw_ = 0.0;
};

} // namespace millsim
