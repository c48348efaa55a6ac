#include "MeshSegAreaDiffusion.h"

#include <cmath>

namespace meshseg {

namespace {

/// The expansion's coefficients: C(2s, s + j) / 4^s, doubled for j > 0 (T_j = T_-j), for j = 0
/// up to where the two tails together are below the tolerance, scaled to sum to 1.
std::vector<double> ExpansionCoefficients(int sweeps, double tolerance)
{
  std::vector<double> coefficients;
  const double s = sweeps;
  double covered = 0.0;
  for (int j = 0; j <= sweeps; ++j)
  {
    const double p = std::exp(std::lgamma(2.0 * s + 1.0) - std::lgamma(s + j + 1.0) - std::lgamma(s - j + 1.0) -
                              2.0 * s * std::log(2.0));
    coefficients.push_back(j == 0 ? p : 2.0 * p);
    covered += coefficients.back();
    if (1.0 - covered < tolerance)
      break;
  }
  for (double& coefficient : coefficients) // constants stay constant, as under the sweeps
    coefficient /= covered;
  return coefficients;
}

} // namespace

void LazyAverageSweeps(const std::vector<int>& neighbourStart, const std::vector<int>& neighbours, int sweeps,
                       std::vector<Vec3>& field)
{
  if (sweeps <= 0 || field.empty())
    return;
  const size_t n = field.size();
  // out = W in: the mean of the neighbours.
  auto average = [&](const std::vector<Vec3>& in, size_t i) {
    const int first = neighbourStart[i], last = neighbourStart[i + 1];
    if (first == last)
      return in[i];
    Vec3 sum(0, 0, 0);
    for (int e = first; e < last; ++e)
      sum += in[static_cast<size_t>(neighbours[static_cast<size_t>(e)])];
    return Vec3(sum / (last - first));
  };
  const std::vector<double> c = ExpansionCoefficients(sweeps, 1e-7);
  // T_0 f = f, T_1 f = W f, T_j+1 f = 2 W T_j f - T_j-1 f; the result sums c_j T_j f.
  std::vector<Vec3> previous = field, current(n), next(n), result(n);
  for (size_t i = 0; i < n; ++i)
  {
    current[i] = average(previous, i);
    result[i] = c[0] * previous[i] + (c.size() > 1 ? c[1] : 0.0) * current[i];
  }
  for (size_t j = 2; j < c.size(); ++j)
  {
    for (size_t i = 0; i < n; ++i)
    {
      next[i] = 2.0 * average(current, i) - previous[i];
      result[i] += c[j] * next[i];
    }
    previous.swap(current);
    current.swap(next);
  }
  field.swap(result);
}

} // namespace meshseg
