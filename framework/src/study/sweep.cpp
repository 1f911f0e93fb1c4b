#include "study/sweep.hpp"

#include "io/atomic_file.hpp"
#include "study/case_pool.hpp"
#include "study/results_csv.hpp"

#include <chrono>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace millsim {

namespace {

std::optional<CaseOutcome> stored_outcome(const fs::path& dir, const StudyCase& c) {
  std::ifstream in(dir / "cases" / c.id / "result.toml", std::ios::binary);
  if (!in) return std::nullopt;
  std::stringstream text;
  text << in.rdbuf();
  auto o = parse_outcome(text.str());
  // The id is a hash: the stored scene itself must match, or the result is someone else's.
  if (!o || o->id != c.id || o->canonical != c.canonical) return std::nullopt;
  // result.toml holds the summary too: a summary.json cut short or lost (a full disk, a
  // careless rm) is written again from it.
  if (o->ok) {
    const fs::path summary = dir / "cases" / c.id / "summary.json";
    std::ifstream stored(summary, std::ios::binary);
    std::stringstream bytes;
    bytes << stored.rdbuf();
    if (!stored || bytes.str() != o->summary_json) write_file_atomically(summary, o->summary_json);
  }
  return o;
}

void store_outcome(const fs::path& dir, const CaseOutcome& o) {
  const fs::path case_dir = dir / "cases" / o.id;
  fs::create_directories(case_dir);
  if (o.ok) write_file_atomically(case_dir / "summary.json", o.summary_json);
  write_file_atomically(case_dir / "result.toml", outcome_text(o)); // last: marks it done
}

CaseOutcome outcome_from(const std::string& message) {
  auto o = parse_outcome(message);
  if (!o) throw std::runtime_error("a rank sent an unreadable case outcome");
  return std::move(*o);
}

std::string all_rows(const StudySpec& study, const std::vector<StudyCase>& cases,
                     const std::vector<std::optional<CaseOutcome>>& outcomes) {
  const bool gross = has_gross_columns(cases);
  std::string text = results_header(study, gross);
  for (size_t k = 0; k < cases.size(); ++k)
    if (outcomes[k]) text += results_row(cases[k], *outcomes[k], gross);
  return text;
}

// The distinct scenes (the first case of each id) and which cases show each.
struct DistinctRuns {
  std::vector<int> runs;
  std::map<std::string, std::vector<size_t>> cases_of;
};

DistinctRuns distinct_runs(const std::vector<StudyCase>& cases) {
  DistinctRuns d;
  for (size_t k = 0; k < cases.size(); ++k) {
    auto& list = d.cases_of[cases[k].id];
    if (list.empty()) d.runs.push_back(static_cast<int>(k));
    list.push_back(k);
  }
  return d;
}

// The outcomes a previous sweep into `output` left, into `outcomes`; returns the runs still to
// do.
std::vector<int> take_stored_outcomes(const fs::path& output, const std::vector<StudyCase>& cases,
                                      DistinctRuns& d,
                                      std::vector<std::optional<CaseOutcome>>& outcomes) {
  std::vector<int> pending;
  for (const int k : d.runs) {
    if (auto o = stored_outcome(output, cases[k])) {
      for (const size_t j : d.cases_of[cases[k].id])
        outcomes[j] = *o;
    } else {
      pending.push_back(k);
    }
  }
  return pending;
}

// Static round-robin: rank r runs pending[r], pending[r + size], ...
std::vector<int> share_of_rank(const std::vector<int>& pending, const Transport& transport) {
  std::vector<int> mine;
  for (size_t k = transport.rank(); k < pending.size(); k += transport.size())
    mine.push_back(pending[k]);
  return mine;
}

} // namespace

std::vector<CaseOutcome> run_sweep(const StudySpec& study, const std::vector<StudyCase>& cases,
                                   const SweepOptions& options, Transport& transport) {
  const auto start = std::chrono::steady_clock::now();
  const bool root = transport.rank() == 0;

  DistinctRuns distinct = distinct_runs(cases);
  const bool gross_columns = has_gross_columns(cases);
  const std::vector<int>& runs = distinct.runs;
  std::vector<std::optional<CaseOutcome>> outcomes(cases.size());
  std::vector<int> pending;
  std::ofstream csv;
  int skipped = 0;
  int done = 0;
  if (root) {
    fs::create_directories(options.output);
    pending = take_stored_outcomes(options.output, cases, distinct, outcomes);
    skipped = static_cast<int>(runs.size() - pending.size());
    done = skipped;
    write_file_atomically(options.output / "results.csv", all_rows(study, cases, outcomes));
    csv.open(options.output / "results.csv", std::ios::app | std::ios::binary);
  }
  transport.broadcast(pending);

  const auto report = [&] {
    if (options.progress)
      options.progress(
          {done, static_cast<int>(runs.size()), skipped,
           std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()});
  };
  if (root) report();

  // Rank 0 records an outcome: its files, then its rows.
  const auto record = [&](CaseOutcome&& o) {
    store_outcome(options.output, o);
    for (const size_t j : distinct.cases_of.at(o.id)) {
      outcomes[j] = o;
      csv << results_row(cases[j], o, gross_columns);
    }
    csv.flush();
    ++done;
    report();
  };

  const std::vector<int> mine = share_of_rank(pending, transport);
  SettledBeds beds;
  SettledBeds* shared_beds = options.share_settled_beds ? &beds : nullptr;
  CasePool<CaseOutcome>::run(
      options.jobs, mine.size(), [&](size_t k) { return run_case(cases[mine[k]], shared_beds); },
      [&](size_t, CaseOutcome&& o) {
        if (root)
          record(std::move(o));
        else
          transport.send_to_root(outcome_text(o));
      },
      [&] {
        if (!root) return;
        while (auto message = transport.receive(false))
          record(outcome_from(*message));
      });
  if (!root) return {};
  while (done < static_cast<int>(runs.size())) {
    record(outcome_from(*transport.receive(true)));
  }
  csv.close();
  write_file_atomically(options.output / "results.csv", all_rows(study, cases, outcomes));
  std::vector<CaseOutcome> out;
  for (auto& o : outcomes)
    out.push_back(std::move(*o));
  return out;
}

} // namespace millsim
