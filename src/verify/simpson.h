// Composite Simpson quadrature, for the replays' and the polynomials' energies.
#pragma once

#include <vector>

namespace stsopt {

// Composite Simpson on equally spaced values; a trapezoid closes an odd panel count.
inline double Simpson(const std::vector<double>& f, double spacing) {
  const int panels = static_cast<int>(f.size()) - 1;
  if (panels < 1) return 0.0;
  const int paired = panels - panels % 2;
  double sum = 0.0;
  for (int i = 0; i < paired; i += 2) sum += f[i] + 4.0 * f[i + 1] + f[i + 2];
  double integral = sum * spacing / 3.0;
  if (paired < panels) integral += 0.5 * spacing * (f[panels - 1] + f[panels]);
  return integral;
}

}  // namespace stsopt
