#pragma once

#include <cmath>
#include <compare>
#include <limits>

namespace cobuild::controller {

/// A non-negative demanding mass stored as its base-2 logarithm (zero is -inf).
/// Score terms 2^(-c·f) underflow a double once c·f passes about 1074; in log
/// space they stay ordered for any blueprint (SPEC §4). Sums use log-sum-exp.
class LogMass {
 public:
  /// The zero mass.
  constexpr LogMass() = default;
  /// The mass 2^log2_value.
  static LogMass FromLog2(double log2_value) { return LogMass(log2_value); }
  /// The mass `value` (>= 0).
  static LogMass FromValue(double value) {
    return LogMass(value > 0.0 ? std::log2(value) : -std::numeric_limits<double>::infinity());
  }

  /// log2 of the mass; -inf for zero.
  double log2() const { return log2_; }
  bool is_zero() const { return log2_ == -std::numeric_limits<double>::infinity(); }
  bool is_positive() const { return !is_zero(); }
  /// The plain value; underflows to 0 below about 2^-1074.
  double ToDouble() const { return std::exp2(log2_); }

  /// Sum, by log-sum-exp.
  LogMass operator+(LogMass other) const;
  /// Product (a sum of logarithms).
  LogMass operator*(LogMass other) const {
    if (is_zero() || other.is_zero()) return {};
    return LogMass(log2_ + other.log2_);
  }
  auto operator<=>(const LogMass& other) const { return log2_ <=> other.log2_; }
  bool operator==(const LogMass& other) const { return log2_ == other.log2_; }

 private:
  constexpr explicit LogMass(double log2_value) : log2_(log2_value) {}
  double log2_{-std::numeric_limits<double>::infinity()};
};

/// Accumulates Σ 2^e over added exponents e without overflow or underflow
/// (online log-sum-exp). The result depends on the order of Add calls only in
/// the last bits; callers add in a fixed order so results are reproducible.
class Log2SumAccumulator {
 public:
  void Add(double exponent);
  /// log2 of the sum; -inf when nothing was added.
  double log2() const;

 private:
  double max_{-std::numeric_limits<double>::infinity()};
  double scaled_sum_{0.0};  // Σ 2^(e - max_)
};

}  // namespace cobuild::controller
