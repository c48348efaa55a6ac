#include "MeshSegImageGeometry.h"

#include <itkImage.h>

#include <algorithm>
#include <cmath>

namespace meshseg {

bool SameImageGeometry(const FloatImage3& a, const FloatImage3& b, std::string* difference)
{
  auto fail = [&](const std::string& what) {
    if (difference)
      *difference = what;
    return false;
  };
  if (a.GetLargestPossibleRegion().GetSize() != b.GetLargestPossibleRegion().GetSize())
    return fail("sizes differ");
  const auto& spacing = a.GetSpacing();
  const auto& otherSpacing = b.GetSpacing();
  const double minimumSpacing = std::min({ spacing[0], spacing[1], spacing[2] });
  for (unsigned d = 0; d < 3; ++d)
  {
    if (std::abs(spacing[d] - otherSpacing[d]) > 1e-4 * spacing[d])
      return fail("spacings differ");
    if (std::abs(a.GetOrigin()[d] - b.GetOrigin()[d]) > 1e-3 * minimumSpacing)
      return fail("origins differ");
    for (unsigned c = 0; c < 3; ++c)
      if (std::abs(a.GetDirection()(d, c) - b.GetDirection()(d, c)) > 1e-5)
        return fail("directions differ");
  }
  return true;
}

} // namespace meshseg
