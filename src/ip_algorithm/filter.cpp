#include "ip_algorithm/filter.h"

#include <algorithm>

namespace stsopt::ip_algorithm {

bool Filter::Acceptable(double theta, double phi) const {
  for (const Entry& entry : entries_)
    if (entry.theta <= theta && entry.phi <= phi) return false;
  return true;
}

void Filter::Add(double theta, double phi) {
  entries_.erase(std::remove_if(entries_.begin(), entries_.end(),
                                [&](const Entry& e) { return e.theta >= theta && e.phi >= phi; }),
                 entries_.end());
  entries_.push_back({theta, phi});
}

}  // namespace stsopt::ip_algorithm
