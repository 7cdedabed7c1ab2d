// A crane transfer problem: the crane, the site, the limits and how to discretize it.
#pragma once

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
};

// Containers already stacked on [from, to], `height` above the ground.
struct Stack {
  double from = 0.0;
  double to = 0.0;
  double height = 0.0;
};

struct Range {
  double min = 0.0;
  double max = 0.0;
};

struct Limits {
  double min_depth = 0.15;            // y_p >= min_depth
  Range rope_length{0.0, 0.75};       // l
  double sway_angle = 0.1;            // |theta| <= sway_angle
  Range trolley_force{-1.0, 1.0};     // F_T
  Range hoist_force{0.0, 8.0};        // F_H
};

struct Discretization {
  int intervals = 100;  // N uniform intervals in x_p
  int degree = 1;       // Legendre collocation points per interval (1..5)
  int aux_degree = 1;   // degree of the epigraph polynomials z_T, z_H per interval (0..3)
};

struct Scenario {
  std::string name = "paper";
  CraneParameters crane;
  Regeneration regeneration;
  double rail_height = 0.75;  // h: height of the trolley rail above the ground
  RestPoint start{0.0, 0.3};
  RestPoint end{1.0, 0.3};
  std::vector<Stack> stacks;  // sorted, non-overlapping, inside [start.x, end.x]
  Limits limits;
  Discretization discretization;
  double alpha = 0.5;  // cost weight: alpha * time + (1 - alpha) * energy

  // Checks every field; on failure names the field and the reason in *error.
  bool IsValid(std::string* error) const;

  // s(x): height of the stack whose [from, to] holds x; on an edge between two stacks the
  // higher one; 0 (the ground) where no stack is given.
  double StackHeightAt(double x) const;

  // h - s(x): the deepest the payload may hang at x.
  double MaxDepthAt(double x) const { return rail_height - StackHeightAt(x); }
};

// The paper's scenario, as reconstructed in the README.
Scenario PaperScenario();

}  // namespace stsopt
