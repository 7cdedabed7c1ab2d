// A crane transfer problem: the crane, the site, the limits and how to discretize it.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace stsopt {

struct CraneParameters {
  double trolley_mass = 1.2;  // m1 [kg]
  double payload_mass = 0.6;  // m2 [kg]
  double gravity = 9.81;      // g [m/s^2]
};

// Share of the braking / lowering power the drives feed back (gamma in [0, 1]).
struct Regeneration {
  double trolley = 0.8;
  double hoist = 0.8;
};

// A payload position at rest; depth is measured down from the trolley rail.
struct RestPoint {
  double x = 0.0;
  double depth = 0.3;
  // [m] start.lift / end.lower (issue 9): the straight rise with the trolley still before any
  // horizontal motion (cell guides, a higher neighbour), or the straight descent after it.
  // 0: the paper's free start and end. > 0 needs "phases": "timed_ends".
  double vertical_travel = 0.0;
  // The depth where the horizontal move begins (start) or ends (end).
  double MoveDepth() const { return depth - vertical_travel; }
};

// Containers already stacked on [from, to], `height` above the ground.
struct Stack {
  double from = 0.0;
  double to = 0.0;
  double height = 0.0;
};

// The box under the spreader. The payload point (what x_p, y_p and the rope refer to) is the
// middle of its bottom face, so the whole bottom, [x_p - width / 2, x_p + width / 2], has to
// clear the stacks. `height` only checks that the box fits under the rail at limits.min_depth;
// the rope length still ends at the payload point (README, "Scenario files").
struct Container {
  double width = 0.0;   // [m] along x, across the rows (2.438 for ISO boxes)
  double height = 0.0;  // [m] bottom face to top face (2.591 for ISO boxes)
};

struct Range {
  double min = 0.0;
  double max = 0.0;
};

struct Limits {
  double min_depth = 0.15;            // y_p >= min_depth
  // l; min > 0: the sway dynamics divide by l. 0.05 never binds in the paper scenario, where
  // l >= y_p >= min_depth.
  Range rope_length{0.05, 0.75};
  double sway_angle = 0.1;            // |theta| <= sway_angle
  Range trolley_force{-1.0, 1.0};     // F_T
  Range hoist_force{0.0, 8.0};        // F_H
  // Safety margin [m] kept above every stack (where s > 0) while the payload moves:
  // y_p <= h - s(x_p) - clearance. Bare ground (s = 0) gets none, and the rest points, where
  // the container is picked up and set down, only need to be on or above the stack top.
  double clearance = 0.0;
  // Drive limits, each > 0 and absent when the drive has none. Held at every interval end and
  // collocation point, where the epigraph rows are.
  std::optional<double> trolley_speed;  // [m/s] |dx_T/dt|, x_T = x_p - l sin(theta)
  std::optional<double> hoist_speed;    // [m/s] |dl/dt|
  std::optional<double> trolley_power;  // [W] |P_T|, motoring or regenerating
  std::optional<double> hoist_power;    // [W] |P_H|
  // [W] z_T + z_H + drives.auxiliary_power, the epigraph bounds on what the crane draws from
  // the grid: an upper bound on P_grid (both drives with their losses, and the auxiliaries).
  std::optional<double> grid_power;
};

// Grid kinds: "uniform" (the paper's) or "graded" (intervals shrink toward both ends).
inline constexpr const char* kUniformGrid = "uniform";
inline constexpr const char* kGradedGrid = "graded";

// Phase kinds (issue 9): "timed_ends" solves the first and last end_share of the travel as
// time-domain phases with free durations around the paper's spatial phase, so the spatial phase
// never sees dx_p = 0; "spatial" is the paper's single spatial phase from rest to rest.
inline constexpr const char* kTimedEndsPhases = "timed_ends";
inline constexpr const char* kSpatialPhases = "spatial";

// Upper bounds of Scenario::IsValid (README, "Scenario files"), so that a typo fails at once
// with exit 2 instead of building an NLP that cannot fit. Each leaves ample room for a real bay:
// a mega-max ship's 25 rows plus the quay lanes are about 40 stacks, resolved by 10-20 intervals
// per row, 400-800 intervals; the convergence study stops at 400. 5000 intervals of degree 5
// are still a problem that fits in memory (~0.3 M variables); the memory estimate of Solve()
// guards the machine below these bounds.
inline constexpr int kMaxIntervals = 5000;
inline constexpr int kMaxStacks = 500;
// Gauss-Legendre points per interval: past 5 the interpolation is not better for this smooth
// dynamics, only the blocks bigger (the paper uses 1).
inline constexpr int kMaxDegree = 5;
inline constexpr int kMaxAuxDegree = 3;
// A time phase covers 5 % of the travel or a vertical lift: 100 intervals resolve it far finer
// than the spatial phase beside it.
inline constexpr int kMaxTimeIntervals = 100;

// The default is "timed_ends" with N = 30 intervals of degree 2 and 8 time intervals per end:
// on the paper it verifies (replay within 1 mm and 1 mm/s of rest, 1 mm clear of every stack)
// at about twice the paper's own single-phase cost. DefaultDiscretization(kSpatialPhases) is
// the paper's own setting, N = 100 of degree 1.
struct Discretization {
  int intervals = 30;   // N intervals in x_p (2..kMaxIntervals)
  int degree = 2;       // Legendre collocation points per interval (1..kMaxDegree)
  int aux_degree = 1;   // degree of the epigraph polynomials z_T, z_H per interval (0..3)
  std::string grid = kUniformGrid;
  // For the graded grid: 0 is uniform, 1 the full cosine x = x0 + L (1 - cos(pi u)) / 2, and in
  // between the two blended. Only the full cosine makes the end intervals O(1/N^2) long in x_p,
  // so O(1/N) in time, where the motion starts and ends at rest.
  double grading = 0.5;
  std::string phases = kTimedEndsPhases;
  // With "timed_ends": intervals of each time phase's own time grid (1..kMaxTimeIntervals).
  int time_intervals = 8;
  // The longest any interval may last, as a share of the payload's sway period 2 pi sqrt(l / g)
  // there (0 < share <= kMaxIntervalPeriods). Absent: no bound (the paper's problem). 0.5 keeps
  // a slow, energy-heavy optimum resolved (README, "The resolution bound").
  std::optional<double> max_interval_periods;
};

// The verification's line for a resolved plan (one sway period per interval, verify.h), so a
// bound above it could not make a plan pass.
inline constexpr double kMaxIntervalPeriods = 1.0;

// The defaults that go with a phase kind: what a scenario file or the command line gets for the
// fields it leaves out once it names `phases`. An unknown kind gets the timed-ends defaults, with
// `phases` kept so that validation names it.
Discretization DefaultDiscretization(const std::string& phases);

// Sets `phases`; a kind other than the current one starts from DefaultDiscretization(phases),
// since one kind's N and degree are a poor fit for the other (timed ends on the paper refuse
// N 10). The command line applies its other options after this.
void SwitchPhases(Discretization* discretization, const std::string& phases);

// For people: "timed ends (8 time intervals per end), N 30, degree 2, aux_degree 1, uniform grid"
// or "spatial phase, N 100, degree 1, aux_degree 1, graded grid (grading 0.5)".
std::string DiscretizationLabel(const Discretization& discretization);

// What a second and a joule are worth against each other: the cost is
// alpha * t_f / time_scale + (1 - alpha) * E / energy_scale. With a price per second of crane
// time c_t and per joule c_E, time_scale = 1 / c_t and energy_scale = 1 / c_E make alpha = 0.5
// the price-weighted cost (README, "A meaningful alpha"). 1 s and 1 J are the paper's choice.
struct ObjectiveScales {
  double time_scale = 1.0;    // [s]
  double energy_scale = 1.0;  // [J]
  // [J/W = s] >= 0: what one watt of the move's peak grid power is worth in joules. The energy
  // term becomes (1 - alpha) (E_grid + peak_weight * max P_grid) / energy_scale. A demand
  // charge c_P per W and month, an energy price c_E per J and n moves a month make it
  // c_P / (n c_E). 0: the peak costs nothing.
  double peak_weight = 0.0;
};

// Friction of a drive's mechanism, against its own speed v (the trolley's dx_T/dt, the drum's
// rope speed -dl/dt): f(v) = coulomb v / sqrt(v^2 + smoothing_speed^2) + viscous v. The square
// root makes the Coulomb step smooth for the NLP; below smoothing_speed it acts as viscous.
struct DriveFriction {
  double coulomb = 0.0;           // [N]
  double viscous = 0.0;           // [N s/m]
  double smoothing_speed = 0.01;  // [m/s] > 0
};

// One drive between the grid and the crane (issue 12; README, "Drive losses"). The neutral
// default (efficiency 1, no loss, no inertia) is the paper's drive, whose regeneration
// efficiency is Scenario::regeneration (drives.<drive>.regeneration_efficiency in a file).
struct DriveTrain {
  double motoring_efficiency = 1.0;  // (0, 1]: grid to rope while the drive draws power
  double copper_loss = 0.0;          // R_eq [W/N^2]: R_eq F_M^2 with F_M the motor's force
  DriveFriction friction;
  double inertia = 0.0;              // [kg] reflected motor and drum inertia
  // No loss and no inertia: the electrical power is the mechanical one.
  bool Lossless() const {
    return copper_loss == 0.0 && friction.coulomb == 0.0 && friction.viscous == 0.0 &&
           inertia == 0.0;
  }
};

// A store on the drives' DC bus, a supercapacitor (issue 12; README, "DC-bus storage"). Its
// charging and discharging powers are taken at the bus, where the grid power is: the grid sees
// the drives and auxiliaries plus the charging less the discharging power.
struct DcBusStorage {
  double capacity = 0.0;        // [J] usable energy, > 0: the charge stays in [0, capacity]
  double power = 0.0;           // [W] > 0: the largest charging and discharging power
  double efficiency = 1.0;      // (0, 1], round trip: sqrt(efficiency) on the way in and out
  double initial_charge = 0.0;  // [J] stored when the move starts, in [0, capacity]
  // [J] the least charge the move must leave (the next move's initial_charge); absent: as much
  // as it found, initial_charge.
  std::optional<double> final_charge;
  double RequiredFinalCharge() const { return final_charge.value_or(initial_charge); }
};

// The drives: how they convert power (the energy model) and, for the verification, how they
// are controlled: speed controlled, each with a PI speed loop around the planned force
// (README, "Verification").
struct Drives {
  // Crossover frequency [rad/s] of each drive's speed loop: Kp = m_eff * bandwidth,
  // Ki = m_eff * bandwidth^2 / 4. 0 turns the loops off (the drive replay is then open loop).
  double speed_loop_bandwidth = 5.0;
  DriveTrain trolley, hoist;
  // [W] lights, air conditioning, spreader hydraulics: drawn the whole move, so it costs
  // auxiliary_power * t_f and adds to every point's grid power.
  double auxiliary_power = 0.0;
  std::optional<DcBusStorage> storage;  // none: the paper's crane, no store
  const DriveTrain& train(int drive) const { return drive == 0 ? trolley : hoist; }
};

struct Scenario {
  std::string name = "paper";
  CraneParameters crane;
  Regeneration regeneration;
  double rail_height = 0.75;  // h: height of the trolley rail above the ground
  RestPoint start{0.0, 0.3};
  RestPoint end{1.0, 0.3};
  // Sorted by from (increasing x, whichever way the move goes), non-overlapping, inside the
  // travel between start.x and end.x; at most kMaxStacks.
  std::vector<Stack> stacks;
  Limits limits;
  // None: the payload is a point, as in the paper.
  std::optional<Container> container;
  Discretization discretization;
  ObjectiveScales objective;
  Drives drives;
  double alpha = 0.5;  // cost weight: alpha * time + (1 - alpha) * energy

  // Checks every field; on failure names the field and the reason in *error.
  bool IsValid(std::string* error) const;

  // s(x): height of the stack whose [from, to] holds x; on an edge between two stacks the
  // higher one; 0 (the ground) where no stack is given.
  double StackHeightAt(double x) const;

  // h - s(x): the deepest the payload may hang at x without touching a stack.
  double MaxDepthAt(double x) const { return rail_height - StackHeightAt(x); }

  // end.x < start.x: from the quay to the ship. The transcription solves its mirror image.
  bool IsLoadingMove() const { return end.x < start.x; }

  // The stack profile the payload point sees when the container's bottom must clear the
  // stacks: max s over [x - w/2, x + w/2], i.e. every stack widened by w/2 on both sides and
  // the overlaps max-combined. Sorted, non-overlapping (touching where the height steps),
  // clipped to the travel. Without a container: the stacks as they are.
  std::vector<Stack> FootprintStacks() const;

  // The same move for a point payload: stacks = FootprintStacks(), no container. Every
  // clearance (bounds, guess, verification) is taken against this.
  Scenario PointPayload() const;

  // The deepest the moving payload may hang over an obstacle of height s: h - s, less
  // limits.clearance where s > 0 (over a stack).
  double SafeDepthOver(double stack_height) const {
    return rail_height - stack_height - (stack_height > 0.0 ? limits.clearance : 0.0);
  }
};

// The alpha at which the cost is proportional to money: a crane second costs
// `price_per_second`, a joule `price_per_joule` (any one currency), so that
// alpha / time_scale : (1 - alpha) / energy_scale = price_per_second : price_per_joule.
double AlphaForPrices(const ObjectiveScales& scales, double price_per_second,
                      double price_per_joule);

// The paper's scenario, as reconstructed in the README, with the default discretization of
// `phases`: kSpatialPhases is the paper's own single spatial phase (N = 100, degree 1).
Scenario PaperScenario(const std::string& phases = kTimedEndsPhases);

}  // namespace stsopt
