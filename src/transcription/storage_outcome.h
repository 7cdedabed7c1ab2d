// What a plan's DC-bus store (storage_rows.h) does, from its NLP point: its bus power and state
// of charge along the move, and the totals solution.json reports.
#pragma once

#include "stsopt/solve.h"
#include "transcription/collocation_problem.h"

namespace stsopt::transcription {

// [W] c_k - d_k over move interval k; 0 without a store.
double StoragePowerOf(const CollocationProblem& problem, const double* x, int move_interval);
// [J] at unit coordinate tau of move interval k: linear in time between the interval's ends,
// as the constant power makes it; 0 without a store.
double ChargeStateAt(const CollocationProblem& problem, const double* x, int move_interval,
                     double tau);
StorageOutcome StorageOf(const CollocationProblem& problem, const double* x);

}  // namespace stsopt::transcription
