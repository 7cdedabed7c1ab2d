// A part of the NLP that spans the whole move rather than one phase: the peak grid power
// variable (peak_power_piece.h) and the DC-bus store (storage_piece.h). Each has variables of
// its own after the phases', with their bounds, guess and scales, terms of the linear
// objective, rows at the points of every phase, and a share of the grid power that the grid
// power rows (drive_limit_rows.h) sum. CollocationProblem keeps a list of them and asks each in
// turn, in the order of their variables.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "stsopt/scenario.h"
#include "transcription/characteristic_scales.h"
#include "transcription/phase_stages.h"
#include "transcription/row_family.h"
#include "transcription/term_assembly.h"

namespace stsopt::transcription {

// What a piece's guess may read of the move's guess: the number of move intervals (all phases
// in time order) and the grid power [W] at unit coordinate tau of a move interval, with the
// terms of the pieces whose guesses are already set.
struct MoveGuess {
  int intervals = 0;
  std::function<double(int move_interval, double tau)> grid_power;
};

class MovePiece {
 public:
  // The piece's variables are [begin, end()).
  explicit MovePiece(int begin) : begin_(begin) {}
  virtual ~MovePiece() = default;
  MovePiece(const MovePiece&) = delete;  // its row families point into it
  MovePiece& operator=(const MovePiece&) = delete;

  int begin() const { return begin_; }
  virtual int end() const = 0;

  // Bounds on its variables (lower and upper start at -inf and inf).
  virtual void SetBounds(std::vector<double>* lower, std::vector<double>* upper) const = 0;
  virtual void SetGuess(const MoveGuess& move, std::vector<double>* x) const = 0;
  // The typical size of each of its variables, for nlp::ScaledProblem.
  virtual void SetScales(const CharacteristicScales& units, std::vector<double>* scales) const = 0;
  // Its terms of the linear objective, whose energies weigh `energy_weight` [1/J].
  virtual void AddObjectiveGradient(double energy_weight, std::vector<double>* gradient) const = 0;
  // Its terms' size in the objective at the guess x, for the objective scale; a term that may
  // vanish there is kept at least as large as `energy_floor` [J] weighs.
  virtual double ObjectiveScaleShare(const std::vector<double>& gradient,
                                     const std::vector<double>& x, double energy_floor,
                                     const CharacteristicScales& units) const = 0;

  // The row families it adds at the points of `phase`, whose interval 0 is the move's interval
  // `first_interval`; they run after the epigraph, grid power and trolley speed rows. The
  // arguments and the piece must outlive them.
  virtual std::vector<std::unique_ptr<RowFamily>> PointFamilies(
      const Scenario& scenario, const PhaseStages& phase, const CharacteristicScales& units,
      int first_interval) const = 0;
  // Its term in the grid power at unit coordinate tau of move interval `move_interval`.
  virtual LinearCombination GridPowerTerm(int move_interval, double tau) const = 0;
  // A combination of its variables that the grid power stays at or below at every grid power
  // row's point; empty when it sets none.
  virtual LinearCombination GridPowerCeiling() const = 0;
  // Its variables or rows join stages that are not neighbours, so the problem declares no
  // stage structure.
  virtual bool CouplesStages() const = 0;

 private:
  int begin_;
};

}  // namespace stsopt::transcription
