#include "MeshSegAttenuation.h"

#include <cmath>
#include <stdexcept>

namespace meshseg {

Attenuation AttenuationFromName(const std::string& name)
{
  if (name == "gauss")
    return Attenuation::Gauss;
  if (name == "cubic")
    return Attenuation::Cubic;
  throw std::invalid_argument("The attenuation must be 'gauss' or 'cubic', got '" + name + "'");
}

const char* AttenuationName(Attenuation attenuation)
{
  return attenuation == Attenuation::Gauss ? "gauss" : "cubic";
}

double AttenuationWeight(Attenuation attenuation, double distance, double kernelSize)
{
  if (distance >= kernelSize)
    return 0.0;
  if (attenuation == Attenuation::Gauss)
  {
    const double sigma = kernelSize / 3.0; // eq. 4.6; the normalisation cancels in eq. 4.5
    return std::exp(-distance * distance / (2.0 * sigma * sigma));
  }
  const double u = distance / kernelSize; // eq. 4.7
  return 2.0 * u * u * u - 3.0 * u * u + 1.0; // eq. 4.8
}

double InjectiveStepLength(Attenuation attenuation, double kernelSize)
{
  if (attenuation == Attenuation::Gauss)
    return kernelSize / 3.0 * std::sqrt(std::exp(1.0));
  return kernelSize / 1.5;
}

} // namespace meshseg
