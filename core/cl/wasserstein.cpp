#include "core/cl/wasserstein.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace otec {

double wasserstein_1d(std::vector<double> a, std::vector<double> b) {
  if (a.empty() || b.empty()) throw std::invalid_argument("wasserstein_1d: an empty sample");
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  // Walk the merged sorted values; between consecutive ones both CDFs are constant.
  const double na = static_cast<double>(a.size()), nb = static_cast<double>(b.size());
  std::size_t i = 0, j = 0;
  double x = std::min(a.front(), b.front()), distance = 0.0;
  while (i < a.size() || j < b.size()) {
    const double next = j == b.size() || (i < a.size() && a[i] <= b[j]) ? a[i] : b[j];
    distance += std::abs(static_cast<double>(i) / na - static_cast<double>(j) / nb) * (next - x);
    x = next;
    while (i < a.size() && a[i] == x) ++i;
    while (j < b.size() && b[j] == x) ++j;
  }
  return distance;
}

}  // namespace otec
