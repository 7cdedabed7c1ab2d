// Random KKT matrices with a transcription's stage structure, for the stage-ordered LDL^T
// (tests/test_stage_ldlt.cpp, bench/stage_ldlt_benchmark.cpp): per stage, variables (the first
// `node` of them the stage's first node, which the stage before reaches) and constraint rows,
// in stage order; a Hessian block on the stage's variables and a few Hessian entries to the
// next node; each constraint row on the stage's variables, the first `node` of them also on
// the next node (-1, as a defect x_k+1 - f(x_k, u_k)); -delta on the constraint diagonal.
#pragma once

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace stsopt::linear_solver {

struct StageKktShape {
  int stages = 10;
  int min_rows = 10, max_rows = 40;  // a stage's variables and constraints
  int node = 4;
  double delta = 0.0;
  double density = 0.5;             // of the Hessian and Jacobian blocks
  bool indefinite_hessian = false;  // some Hessian diagonals negative
  // log10 spread of a diagonal congruence (keeps the inertia, spreads the rows' magnitudes).
  double row_scale = 0.0;
  int duplicate_rows = 0;  // per stage, constraint rows that repeat another (rank-deficient J)
  // Every stage but the last gets a constraint row on the next node alone: that stage's block
  // is singular on its own (with delta = 0) though the matrix is not.
  bool next_node_rows = false;
  // Per stage, slack rows as IPOPT's: a barrier term 10^U(-6, 2) on the diagonal and -1 to one
  // constraint row of the stage each.
  int slacks = 0;
};

// Lower-triangle MA27 triplets (1-based), each entry once; `unscaled` holds the values before
// the congruence (same pattern), whose inertia the scaled matrix keeps.
struct RandomStageKkt {
  int dimension = 0;
  std::vector<int> rows, cols;
  std::vector<double> values, unscaled;
  std::vector<int> stage_begin;
  std::vector<int> constraint_rows;  // 0-based, ascending
  int slack_rows = 0;
};

inline RandomStageKkt MakeStageKkt(const StageKktShape& shape, std::mt19937* random) {
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::uniform_int_distribution<int> size(shape.min_rows, shape.max_rows);
  RandomStageKkt kkt;
  std::vector<int> variables(shape.stages), constraints(shape.stages);
  kkt.stage_begin.push_back(0);
  for (int s = 0; s < shape.stages; ++s) {
    const int rows = size(*random);
    variables[s] = std::max(shape.node, (3 * rows + 4) / 5);
    constraints[s] = std::max(shape.node, rows - variables[s]);
    kkt.stage_begin.push_back(kkt.stage_begin.back() + variables[s] + constraints[s] +
                              std::min(shape.slacks, constraints[s]));
  }
  kkt.dimension = kkt.stage_begin.back();
  auto add = [&](int i, int j, double v) {  // 0-based, any triangle
    kkt.rows.push_back(std::max(i, j) + 1);
    kkt.cols.push_back(std::min(i, j) + 1);
    kkt.unscaled.push_back(v);
  };
  for (int s = 0; s < shape.stages; ++s) {
    const int v0 = kkt.stage_begin[s], nv = variables[s], c0 = v0 + nv, nc = constraints[s];
    const bool last = s + 1 == shape.stages;
    const int next0 = last ? -1 : kkt.stage_begin[s + 1];
    for (int i = 0; i < nv; ++i) {
      double diagonal = 1.0 + 2.0 * uniform(*random);
      if (shape.indefinite_hessian && uniform(*random) < 0.3) diagonal = -diagonal;
      add(v0 + i, v0 + i, diagonal);
      for (int j = 0; j < i; ++j)
        if (uniform(*random) < shape.density * 0.5) add(v0 + i, v0 + j, 0.3 * normal(*random));
    }
    if (!last)
      for (int i = 0; i < shape.node; ++i) add(v0 + nv - 1 - i, next0 + i, 0.1 * normal(*random));
    // Constraint rows: own part, then the next node.
    std::vector<std::vector<std::pair<int, double>>> row(nc);
    for (int r = 0; r < nc; ++r) {
      for (int j = 0; j < nv; ++j)
        if (uniform(*random) < shape.density || j == r % nv)
          row[r].push_back({v0 + j, normal(*random)});
      if (!last && r < shape.node) row[r].push_back({next0 + r, -1.0});
    }
    if (shape.next_node_rows && !last)
      row[nc - 1] = {{next0, 1.0}, {next0 + 1, 0.5}};
    for (int d = 0; d < shape.duplicate_rows && d + 1 < nc; ++d) row[nc - 1 - d] = row[d];
    for (int r = 0; r < nc; ++r) {
      kkt.constraint_rows.push_back(c0 + r);
      add(c0 + r, c0 + r, -shape.delta);
      for (const auto& [column, value] : row[r]) add(c0 + r, column, value);
    }
    std::uniform_real_distribution<double> barrier(-6.0, 2.0);
    for (int r = 0; r < std::min(shape.slacks, nc); ++r) {
      const int slack = c0 + nc + r;
      add(slack, slack, std::pow(10.0, barrier(*random)));
      add(slack, c0 + nc - 1 - r, -1.0);
      ++kkt.slack_rows;
    }
  }
  std::vector<double> scale(kkt.dimension);
  std::uniform_real_distribution<double> exponent(-shape.row_scale, shape.row_scale);
  for (double& s : scale) s = std::pow(10.0, exponent(*random));
  kkt.values.resize(kkt.unscaled.size());
  for (size_t t = 0; t < kkt.values.size(); ++t)
    kkt.values[t] = scale[kkt.rows[t] - 1] * scale[kkt.cols[t] - 1] * kkt.unscaled[t];
  return kkt;
}

}  // namespace stsopt::linear_solver
