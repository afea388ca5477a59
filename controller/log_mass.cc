#include "controller/log_mass.h"

#include <algorithm>

namespace cobuild::controller {

LogMass LogMass::operator+(LogMass other) const {
  if (is_zero()) return other;
  if (other.is_zero()) return *this;
  const double hi = std::max(log2_, other.log2_);
  const double lo = std::min(log2_, other.log2_);
  return LogMass(hi + std::log2(1.0 + std::exp2(lo - hi)));
}

void Log2SumAccumulator::Add(double exponent) {
  if (exponent == -std::numeric_limits<double>::infinity()) return;
  if (exponent > max_) {
    scaled_sum_ = scaled_sum_ * std::exp2(max_ - exponent) + 1.0;
    max_ = exponent;
  } else {
    scaled_sum_ += std::exp2(exponent - max_);
  }
}

double Log2SumAccumulator::log2() const {
  if (scaled_sum_ == 0.0) return -std::numeric_limits<double>::infinity();
  return max_ + std::log2(scaled_sum_);
}

}  // namespace cobuild::controller
