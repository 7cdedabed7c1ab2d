// The filter of the line search (Waechter & Biegler 2006, section 2.3): pairs (theta, phi) of
// constraint violation and barrier objective that a trial point must improve on in at least
// one of the two. Cleared when the barrier parameter changes (phi is another function then).
#pragma once

#include <vector>

namespace stsopt::ip_algorithm {

class Filter {
 public:
  // False when an entry has theta_F <= theta and phi_F <= phi (the trial is dominated).
  bool Acceptable(double theta, double phi) const;
  // Adds (theta, phi), dropping the entries it dominates.
  void Add(double theta, double phi);
  void Clear() { entries_.clear(); }
  int size() const { return static_cast<int>(entries_.size()); }

 private:
  struct Entry {
    double theta, phi;
  };
  std::vector<Entry> entries_;
};

}  // namespace stsopt::ip_algorithm
