// millsim._sweep: a study run as `millsim sweep STUDY --output DIR --jobs N` runs it (the
// study room's runner, on threads of this process), with the GIL released.
#include "bindings.hpp"

#include "output/output_lock.hpp"
#include "study/study_cases.hpp"
#include "study/study_spec.hpp"
#include "study/sweep.hpp"
#include "study/transport.hpp"

#include <pybind11/stl/filesystem.h>

#include <algorithm>

namespace py = pybind11;
namespace fs = std::filesystem;

namespace millsim::python {

namespace {

// Returns how many cases blew up numerically (status "unstable" in results.csv).
long sweep(const fs::path& study_file, const fs::path& output, int jobs) {
  if (jobs < 1) throw py::value_error("jobs must be at least 1");
  const StudySpec study = parse_study_file(study_file); // every case checked before any run
  const std::vector<StudyCase> cases = expand_study(study, {});
  const OutputLock lock(output);
  LocalTransport transport;
  std::vector<CaseOutcome> outcomes;
  {
    py::gil_scoped_release released;
    outcomes = run_sweep(study, cases, SweepOptions{output, jobs, {}}, transport);
  }
  return std::count_if(outcomes.begin(), outcomes.end(),
                       [](const CaseOutcome& o) { return !o.ok; });
}

} // namespace

void bind_sweep(py::module_& m) {
  m.def(
      "_sweep",
      [](const fs::path& study, const fs::path& output, int jobs) {
        return with_python_laws([&] { return sweep(study, output, jobs); });
      },
      py::arg("study"), py::arg("output"), py::arg("jobs"),
        "Runs a study as `millsim sweep` does; millsim.sweep reads its results.csv");
}

} // namespace millsim::python
