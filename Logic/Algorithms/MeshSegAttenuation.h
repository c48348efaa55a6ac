#pragma once
// Attenuation functions (sec. 4.7): how much of the deformation vector a vertex at distance x
// from the centre receives, for kernel size k. Both are 1 at x = 0; beyond k the weight is 0.
// - Gaussian (eq. 4.5, 4.6, the default): gauss(x) / gauss(0) with sigma = k / 3,
//   i.e. exp(-x^2 / (2 (k/3)^2)); at x = k it is exp(-4.5) = 0.011.
// - Cubic (eq. 4.7, 4.8): 2 u^3 - 3 u^2 + 1 with u = x / k.
// The distance is the shortest edge-path distance that defines the deformation area (sec.
// 4.15.1), so that the weight falls to (nearly) zero at the area's border; eq. 4.5 writes the
// Euclidean distance, which is shorter on a curved surface and would leave a step at the border.

#include "MeshSegAlgorithmsExport.h"

#include <string>

namespace meshseg {

enum class Attenuation
{
  Gauss,
  Cubic
};

/// "gauss" or "cubic"; throws std::invalid_argument otherwise.
MESHSEGALGORITHMS_EXPORT Attenuation AttenuationFromName(const std::string& name);
MESHSEGALGORITHMS_EXPORT const char* AttenuationName(Attenuation attenuation);

/// The weight of eq. 4.5 or 4.7 for distance >= 0 and kernel size > 0.
MESHSEGALGORITHMS_EXPORT double AttenuationWeight(Attenuation attenuation, double distance, double kernelSize);

/// The longest step |d| for which the space map x -> x + d w(|x - c|) is injective: 1 / max|w'|.
/// Its Jacobian I + d (grad w)^T has determinant 1 + d . grad w, positive while |d| max|w'| < 1.
/// Gaussian: max|w'| = e^(-1/2) / sigma at x = sigma, so sigma sqrt(e) = 0.5496 k; cubic:
/// max|w'| = 1.5 / k at x = k / 2, so 2k / 3 (von Funck, Theisel and Seidel 2006).
MESHSEGALGORITHMS_EXPORT double InjectiveStepLength(Attenuation attenuation, double kernelSize);

} // namespace meshseg
