// Order statistics of a sample, one meaning everywhere (benchmark tables, summaries, reports):
// quantile(v, q) interpolates linearly between the sorted values at position q·(n − 1) (numpy's
// default, "linear"), so p10 is quantile(v, 0.1) and the median is quantile(v, 0.5), the mean of the
// two middle values for an even count. An empty sample gives 0.
#pragma once

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace aisketch {

inline double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = std::clamp(q, 0.0, 1.0) * double(v.size() - 1);
  const std::size_t lo = std::size_t(std::floor(pos)), hi = std::min(v.size() - 1, lo + 1);
  return v[lo] + (v[hi] - v[lo]) * (pos - double(lo));
}

inline double median(std::vector<double> v) { return quantile(std::move(v), 0.5); }

}  // namespace aisketch
