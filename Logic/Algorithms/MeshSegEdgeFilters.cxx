#include "MeshSegEdgeFilters.h"

#include <itkDerivativeOperator.h>
#include <itkGaussianOperator.h>
#include <itkLaplacianOperator.h>
#include <itkMultiThreaderBase.h>

#include <algorithm>
#include <cmath>

namespace meshseg {

namespace {

/// Calls f(k) for every plane k of the block on ITK's threads.
template <typename F> void ForEachPlane(int64_t planes, F&& f)
{
  itk::MultiThreaderBase::New()->ParallelizeArray(
    0, static_cast<itk::SizeValueType>(planes), [&f](itk::SizeValueType k) { f(static_cast<int64_t>(k)); }, nullptr);
}

/// One pass of the separable Gaussian along \p axis: out = sum over t of c[t] in[clamped + t - r],
/// summed in double from the first tap to the last, as NeighborhoodInnerProduct does.
void GaussianPass(const float* in, const VoxelBlock& block, int axis, const std::vector<double>& c, float* out)
{
  const int64_t nx = block.size[0], ny = block.size[1], nz = block.size[2];
  const int64_t r = static_cast<int64_t>(c.size() / 2);
  const int64_t extent = block.size[axis];
  const int64_t stride = axis == 0 ? 1 : axis == 1 ? nx : nx * ny;
  ForEachPlane(nz, [&](int64_t k) {
    std::vector<double> sum(static_cast<size_t>(nx));
    for (int64_t j = 0; j < ny; ++j)
    {
      const int64_t row = (k * ny + j) * nx;
      float* target = out + row;
      if (axis == 0)
      {
        for (int64_t i = 0; i < nx; ++i)
        {
          double s = 0.0;
          for (int64_t t = -r; t <= r; ++t)
            s += c[static_cast<size_t>(t + r)] * static_cast<double>(in[row + std::clamp<int64_t>(i + t, 0, nx - 1)]);
          target[i] = static_cast<float>(s);
        }
        continue;
      }
      // Along j or k the taps are whole rows: summed row by row, each voxel still tap after tap.
      const int64_t at = axis == 1 ? j : k;
      std::fill(sum.begin(), sum.end(), 0.0);
      for (int64_t t = -r; t <= r; ++t)
      {
        const float* source = in + row + (std::clamp<int64_t>(at + t, 0, extent - 1) - at) * stride;
        const double weight = c[static_cast<size_t>(t + r)];
        for (int64_t i = 0; i < nx; ++i)
          sum[static_cast<size_t>(i)] += weight * static_cast<double>(source[i]);
      }
      for (int64_t i = 0; i < nx; ++i)
        target[i] = static_cast<float>(sum[static_cast<size_t>(i)]);
    }
  });
}

} // namespace

void SmoothAsDiscreteGaussian(const float* in, const VoxelBlock& block, double variance, int maximumKernelWidth,
                              float* out, std::vector<float>& scratch)
{
  // The kernels as DiscreteGaussianImageFilter makes them; truncating them to the thesis' kernel
  // size is intended, and GaussianOperator warns about it every time.
  std::array<std::vector<double>, 3> kernels;
  const bool warnings = itk::Object::GetGlobalWarningDisplay();
  itk::Object::SetGlobalWarningDisplay(false);
  for (unsigned d = 0; d < 3; ++d)
  {
    itk::GaussianOperator<double, 3> gaussian;
    gaussian.SetDirection(d);
    gaussian.SetVariance(variance / (block.spacing[d] * block.spacing[d]));
    gaussian.SetMaximumKernelWidth(static_cast<unsigned>(maximumKernelWidth));
    gaussian.SetMaximumError(0.01);
    gaussian.CreateDirectional();
    kernels[d].assign(gaussian.Begin(), gaussian.End());
  }
  itk::Object::SetGlobalWarningDisplay(warnings);
  scratch.resize(static_cast<size_t>(block.Count()));
  GaussianPass(in, block, 2, kernels[2], out);
  GaussianPass(out, block, 1, kernels[1], scratch.data());
  GaussianPass(scratch.data(), block, 0, kernels[0], out);
}

void LaplacianAsITK(const float* in, const VoxelBlock& block, float* out)
{
  itk::LaplacianOperator<float, 3> laplacian;
  const double scalings[3] = { 1.0 / block.spacing[0], 1.0 / block.spacing[1], 1.0 / block.spacing[2] };
  laplacian.SetDerivativeScalings(scalings);
  laplacian.CreateOperator();
  // The 3 x 3 x 3 operator's non-zero entries in its order: -k, -j, -i, the centre, +i, +j, +k.
  const double ck = laplacian[4], cj = laplacian[10], ci = laplacian[12], centre = laplacian[13];
  const int64_t nx = block.size[0], ny = block.size[1], nz = block.size[2];
  ForEachPlane(nz, [&](int64_t k) {
    const int64_t below = std::max<int64_t>(k - 1, 0) - k, above = std::min<int64_t>(k + 1, nz - 1) - k;
    for (int64_t j = 0; j < ny; ++j)
    {
      const int64_t front = std::max<int64_t>(j - 1, 0) - j, back = std::min<int64_t>(j + 1, ny - 1) - j;
      const int64_t row = (k * ny + j) * nx;
      for (int64_t i = 0; i < nx; ++i)
      {
        const int64_t v = row + i;
        const int64_t left = i > 0 ? v - 1 : v, right = i + 1 < nx ? v + 1 : v;
        double s = 0.0;
        s += ck * static_cast<double>(in[v + below * nx * ny]);
        s += cj * static_cast<double>(in[v + front * nx]);
        s += ci * static_cast<double>(in[left]);
        s += centre * static_cast<double>(in[v]);
        s += ci * static_cast<double>(in[right]);
        s += cj * static_cast<double>(in[v + back * nx]);
        s += ck * static_cast<double>(in[v + above * nx * ny]);
        out[v] = static_cast<float>(s);
      }
    }
  });
}

void CannyAsITK(const float* in, const VoxelBlock& block, float upper, float lower, float* out,
                std::vector<float>& scratch)
{
  // CannyEdgeDetectionImageFilter's derivative operators (float; ITK's sign convention) and its
  // arithmetic: float where its variables are float, double where it promotes.
  itk::DerivativeOperator<float, 3> first, second;
  first.SetDirection(0);
  first.SetOrder(1);
  first.CreateDirectional();
  second.SetDirection(0);
  second.SetOrder(2);
  second.CreateDirectional();
  const float d1[3] = { first[0], first[1], first[2] }, d2[3] = { second[0], second[1], second[2] };
  const int64_t nx = block.size[0], ny = block.size[1], nz = block.size[2], count = block.Count();
  const int64_t size[3] = { nx, ny, nz }, stride[3] = { 1, nx, nx * ny };
  // The voxel one step along axis d from v (at coordinate c along d), clamped (zero flux).
  auto step = [&](int64_t v, int64_t c, int d, int s) {
    return c + s < 0 || c + s >= size[d] ? v : v + s * stride[d];
  };
  auto derivative = [&](const float* image, const float* c, int64_t v, const int64_t* at, int d) {
    double sum = 0.0;
    sum += static_cast<double>(c[0]) * static_cast<double>(image[step(v, at[d], d, -1)]);
    sum += static_cast<double>(c[1]) * static_cast<double>(image[v]);
    sum += static_cast<double>(c[2]) * static_cast<double>(image[step(v, at[d], d, 1)]);
    return static_cast<float>(sum);
  };
  float* secondDerivative = out;
  scratch.resize(static_cast<size_t>(count));
  float* strength = scratch.data();
  // 1. The second derivative along the gradient (ComputeCannyEdge).
  ForEachPlane(nz, [&](int64_t k) {
    for (int64_t j = 0; j < ny; ++j)
      for (int64_t i = 0; i < nx; ++i)
      {
        const int64_t v = (k * ny + j) * nx + i;
        const int64_t at[3] = { i, j, k };
        float dx[3], dxx[3];
        for (int d = 0; d < 3; ++d)
        {
          dx[d] = derivative(in, d1, v, at, d);
          dxx[d] = derivative(in, d2, v, at, d);
        }
        float deriv = 0.0f;
        for (int a = 0; a < 2; ++a)
          for (int b = a + 1; b < 3; ++b)
          {
            const int64_t am = step(v, at[a], a, -1), ap = step(v, at[a], a, 1);
            auto across = [&](int64_t u, int s) { // u moved along b by s, from u's own coordinate
              const int64_t cb = at[b];
              return in[cb + s < 0 || cb + s >= size[b] ? u : u + s * stride[b]];
            };
            const float dxy = static_cast<float>(0.25 * across(am, -1) - 0.25 * across(am, 1) - 0.25 * across(ap, -1) +
                                                 0.25 * across(ap, 1));
            deriv = static_cast<float>(deriv + 2.0 * dx[a] * dx[b] * dxy);
          }
        float gradient = static_cast<float>(0.0001);
        for (int d = 0; d < 3; ++d)
        {
          deriv += dx[d] * dx[d] * dxx[d];
          gradient += dx[d] * dx[d];
        }
        secondDerivative[v] = deriv / gradient;
      }
  });
  // 2. Where the third derivative along the gradient is not positive, the gradient's magnitude
  // (ThreadedCompute2ndDerivativePos).
  ForEachPlane(nz, [&](int64_t k) {
    for (int64_t j = 0; j < ny; ++j)
      for (int64_t i = 0; i < nx; ++i)
      {
        const int64_t v = (k * ny + j) * nx + i;
        const int64_t at[3] = { i, j, k };
        float gradient = static_cast<float>(0.0001), dx[3], dx1[3];
        for (int d = 0; d < 3; ++d)
        {
          dx[d] = derivative(in, d1, v, at, d);
          gradient += dx[d] * dx[d];
          dx1[d] = derivative(secondDerivative, d1, v, at, d);
        }
        gradient = static_cast<float>(std::sqrt(static_cast<double>(gradient)));
        float along = 0.0f;
        for (int d = 0; d < 3; ++d)
          along += dx1[d] * (dx[d] / gradient);
        strength[v] = static_cast<float>(along <= 0.0f) * gradient;
      }
  });
  // 3. Non-maximum suppression: the zero crossings of the second derivative (ZeroCrossingImageFilter:
  // a sign change towards a face neighbour, the voxel nearer zero, ties to the voxel before),
  // times the strength.
  std::vector<float>& suppressed = scratch; // in place: a voxel's strength is read only by itself
  ForEachPlane(nz, [&](int64_t k) {
    for (int64_t j = 0; j < ny; ++j)
      for (int64_t i = 0; i < nx; ++i)
      {
        const int64_t v = (k * ny + j) * nx + i;
        const int64_t at[3] = { i, j, k };
        const float here = secondDerivative[v];
        float crossing = 0.0f;
        for (int n = 0; n < 6 && crossing == 0.0f; ++n)
        {
          const int d = n % 3, s = n < 3 ? -1 : 1;
          const float there = secondDerivative[step(v, at[d], d, s)];
          if ((here < 0.0f && there > 0.0f) || (here > 0.0f && there < 0.0f) || (here == 0.0f && there != 0.0f) ||
              (here != 0.0f && there == 0.0f))
          {
            const float a = std::abs(here), b = std::abs(there);
            if (a < b || (a == b && n >= 3))
              crossing = 1.0f;
          }
        }
        suppressed[static_cast<size_t>(v)] = strength[v] * crossing;
      }
  });
  // 4. Hysteresis (HysteresisThresholding, FollowEdge): from each voxel above the upper threshold
  // through the 26 neighbours above the lower one. The set does not depend on the order.
  std::fill(out, out + count, 0.0f); // the second derivative is no longer needed
  std::vector<int64_t> stack;
  for (int64_t seed = 0; seed < count; ++seed)
  {
    if (!(suppressed[static_cast<size_t>(seed)] > upper) || out[seed] == 1.0f)
      continue;
    out[seed] = 1.0f;
    stack.assign(1, seed);
    while (!stack.empty())
    {
      const int64_t v = stack.back();
      stack.pop_back();
      const int64_t i = v % nx, j = (v / nx) % ny, k = v / (nx * ny);
      for (int64_t dk = -1; dk <= 1; ++dk)
        for (int64_t dj = -1; dj <= 1; ++dj)
          for (int64_t di = -1; di <= 1; ++di)
          {
            const int64_t a = i + di, b = j + dj, c = k + dk;
            if (a < 0 || a >= nx || b < 0 || b >= ny || c < 0 || c >= nz)
              continue;
            const int64_t w = (c * ny + b) * nx + a;
            if (suppressed[static_cast<size_t>(w)] > lower && out[w] != 1.0f)
            {
              out[w] = 1.0f;
              stack.push_back(w);
            }
          }
    }
  }
}

} // namespace meshseg
