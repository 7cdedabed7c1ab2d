// Legs per second of `stsopt plan` (PlanBay): the small bay's 9 legs at one alpha, verified,
// in this process (jobs 1) and in two worker processes (jobs 2), and the journal's cost: the
// same plan with a journal to append to, and a rerun that takes every leg from it. Run: make
// bench BENCH_FILTER=Plan.
#include <unistd.h>

#include <filesystem>
#include <string>

#include <benchmark/benchmark.h>

#include "stsopt/bay.h"
#include "stsopt/leg_journal.h"
#include "stsopt/plan.h"

namespace {

namespace fs = std::filesystem;

const std::string kSmallBay = std::string(STSOPT_SOURCE_DIR) + "/tests/data/small_bay.json";

// `journal_mode`: 0 none, 1 a fresh journal each iteration, 2 a full one (every leg taken).
void Plan(benchmark::State& state, int journal_mode) {
  stsopt::Bay bay;
  std::string error;
  if (!stsopt::LoadBay(kSmallBay, &bay, &error)) {
    state.SkipWithError(error.c_str());
    return;
  }
  stsopt::PlanOptions options;
  options.alphas = {0.5};
  options.jobs = static_cast<int>(state.range(0));
  char pattern[] = "/tmp/stsopt_bench_plan.XXXXXX";
  const fs::path folder = journal_mode == 0 ? fs::path() : fs::path(mkdtemp(pattern));
  const std::string journal_path = (folder / stsopt::kLegJournalName).string();
  if (journal_mode == 2) {  // filled once, outside the timing
    stsopt::LegJournal journal;
    options.journal = &journal;
    if (!journal.Open(journal_path, &error) || stsopt::PlanBay(bay, options, &error).legs.empty())
      state.SkipWithError(error.c_str());
  }
  int legs = 0, solved = 0;
  for (auto _ : state) {
    stsopt::LegJournal journal;
    if (journal_mode == 1) fs::remove(journal_path);
    if (journal_mode != 0) {
      if (!journal.Open(journal_path, &error)) {
        state.SkipWithError(error.c_str());
        break;
      }
      options.journal = &journal;
    }
    const stsopt::BayPlan plan = stsopt::PlanBay(bay, options, &error);
    if (plan.legs.empty() || plan.converged_count() != static_cast<int>(plan.legs.size())) {
      state.SkipWithError(plan.legs.empty() ? error.c_str() : "a leg did not converge");
      break;
    }
    legs += static_cast<int>(plan.legs.size());
    solved += plan.solved;
  }
  state.counters["legs_per_s"] = benchmark::Counter(legs, benchmark::Counter::kIsRate);
  state.counters["solved"] = solved / std::max<int64_t>(1, state.iterations());
  if (journal_mode != 0) fs::remove_all(folder);
}

void BM_PlanSmallBay(benchmark::State& state) { Plan(state, 0); }
void BM_PlanSmallBayJournalled(benchmark::State& state) { Plan(state, 1); }
void BM_PlanSmallBayFromJournal(benchmark::State& state) { Plan(state, 2); }

BENCHMARK(BM_PlanSmallBay)->Arg(1)->Arg(2)->ArgName("jobs")->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true)
    ->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(BM_PlanSmallBayJournalled)->Arg(2)->ArgName("jobs")->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true)
    ->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(BM_PlanSmallBayFromJournal)->Arg(2)->ArgName("jobs")->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true)
    ->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
