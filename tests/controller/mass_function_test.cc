// Hand-worked examples for each equation of the demanding mass (paper IV).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include "controller/mass_function.h"

namespace cobuild::controller {
namespace {

TEST(Score, HandWorked) {
  // eq. 11 with c = 2, f = {0, 1, 1}: 2^0 + 2^-2 + 2^-2 = 1.5
  Score s(2);
  for (double f : {0.0, 1.0, 1.0}) s.Add(f);
  EXPECT_DOUBLE_EQ(s.value().ToDouble(), 1.5);
  // the empty set scores 0
  EXPECT_TRUE(Score(3).value().is_zero());
  // c = 3, f = {2}: 2^-6 = 0.015625
  Score t(3);
  t.Add(2);
  EXPECT_DOUBLE_EQ(t.value().ToDouble(), 0.015625);
}

// eq. 12-14: for integer f and |X| <= c, score orders sets lexicographically
// by the number of members with the lowest f, then the next lowest, ...
TEST(Score, TieringOverRandomMultisets) {
  std::mt19937 rng(12);
  int checked = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const int c = 1 + static_cast<int>(rng() % 8);
    const int top = 1 + static_cast<int>(rng() % 6);
    auto draw = [&] {
      std::vector<int> x(rng() % (c + 1));
      for (int& f : x) f = static_cast<int>(rng() % (top + 1));
      return x;
    };
    const std::vector<int> a = draw(), b = draw();
    Score sa(c), sb(c);
    for (int f : a) sa.Add(f);
    for (int f : b) sb.Add(f);
    // the lexicographic comparison of eq. 12: counts per level, lowest first
    int expect = 0;
    for (int level = 0; level <= top && expect == 0; ++level) {
      const auto ca = std::count(a.begin(), a.end(), level);
      const auto cb = std::count(b.begin(), b.end(), level);
      if (ca != cb) expect = ca > cb ? 1 : -1;
    }
    const int got = sa.value() > sb.value() ? 1 : sa.value() < sb.value() ? -1 : 0;
    ASSERT_EQ(got, expect) << "c=" << c << " trial " << trial;
    ++checked;
  }
  EXPECT_EQ(checked, 20000);
}

// c·f past ~1074 underflows a double; in log space sets that differ at their
// lowest level still compare right. (Ties at the lowest level broken at a
// level c·Δf > 52 below are beyond a double's 53-bit mantissa: README.)
TEST(Score, HighDegreeDoesNotUnderflow) {
  const int c = 600;
  Score all_two(c), one_three(c), three(c);
  for (int i = 0; i < 600; ++i) all_two.Add(2);  // 600 · 2^-1200
  for (int i = 0; i < 599; ++i) one_three.Add(2);
  one_three.Add(3);                                // 599 · 2^-1200 + 2^-1800
  three.Add(3);                                    // 2^-1800
  EXPECT_EQ(std::exp2(-1200.0), 0.0);              // what a plain double would give
  EXPECT_GT(all_two.value(), one_three.value());
  EXPECT_GT(one_three.value(), three.value());
  EXPECT_NEAR(all_two.value().log2(), -1200.0 + std::log2(600.0), 1e-9);
}

TEST(KDist, Bounds) {
  // eq. 18: 1/2 + (dist - 1) / (2 (max(maxd, 2) - 1))
  EXPECT_DOUBLE_EQ(KDist(1, 5), 0.5);
  EXPECT_DOUBLE_EQ(KDist(5, 5), 1.0);
  EXPECT_DOUBLE_EQ(KDist(3, 5), 0.75);  // 1/2 + 2/8
  EXPECT_DOUBLE_EQ(KDist(1, 1), 0.5);   // max(1, 2) = 2
  EXPECT_DOUBLE_EQ(KDist(2, 1), 1.0);
  for (int maxd = 1; maxd < 50; ++maxd) {
    for (int d = 1; d <= std::max(maxd, 2); ++d) {
      EXPECT_GE(KDist(d, maxd), 0.5);
      EXPECT_LE(KDist(d, maxd), 1.0);
    }
  }
}

TEST(Beta, EmptyGraphsGiveOne) {
  EXPECT_DOUBLE_EQ(Beta(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(Beta(3, 0), 1.0);
  EXPECT_DOUBLE_EQ(Beta(0, 4), 1.0);
  EXPECT_DOUBLE_EQ(Beta(3, 2), 1.5);  // eq. 20
}

TEST(GPrime, Gamma) {
  // max deg⁺ = 3, deg⁺(u) = 1 -> g = 2; β = 1.5 -> g' = 1.5 (2 + γ)
  EXPECT_DOUBLE_EQ(GPrime(1.5, 3, 1, -1), 1.5);
  EXPECT_DOUBLE_EQ(GPrime(1.5, 3, 1, 0), 3.0);
  EXPECT_DOUBLE_EQ(GPrime(1.5, 3, 1, 1), 4.5);
}

TEST(Epsilon, BelowEveryTerm) {
  // c = 2, max needs 1, max access_from 2: f_max = max(2, 3) = 3; ε = 2^(-2·4-2)
  EXPECT_DOUBLE_EQ(Log2Epsilon(2, 1, 2), -10.0);
  // the smallest possible term: kdist = 1/2 times 2^(-c f_max)
  for (int c = 1; c < 20; ++c) {
    for (int needs = 0; needs < 6; ++needs) {
      for (int access = 0; access < 6; ++access) {
        const int max_out = std::max(access, 1);
        const double beta = Beta(needs, max_out);
        const double worst_g = GPrime(beta, max_out, 0, 1);
        const double smallest = -1.0 - c * std::max<double>(worst_g, needs);
        EXPECT_LT(Log2Epsilon(c, needs, access), smallest);
      }
    }
  }
}

}  // namespace
}  // namespace cobuild::controller
