#include "controller/mass_function.h"

#include <algorithm>

namespace cobuild::controller {

double KDist(int dist, int max_dist) {
  const int top = std::max(max_dist, 2);
  return 0.5 + static_cast<double>(dist - 1) / (2.0 * static_cast<double>(top - 1));
}

double Beta(int max_deg_in_gp, int max_deg_out_gr) {
  if (max_deg_in_gp == 0 || max_deg_out_gr == 0) return 1.0;
  return static_cast<double>(max_deg_in_gp) / static_cast<double>(max_deg_out_gr);
}

double GPrime(double beta, int max_deg_out_gr, int deg_out_gr, int gamma) {
  const double g = static_cast<double>(max_deg_out_gr - deg_out_gr);
  return beta * (g + gamma);
}

double Log2Epsilon(int c, int max_needs, int max_access_from) {
  const double f_max = static_cast<double>(std::max(2 * max_needs, max_access_from + 1));
  return -static_cast<double>(c) * (f_max + 1.0) - 2.0;
}

}  // namespace cobuild::controller
