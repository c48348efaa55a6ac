#pragma once
// Do two images share one voxel grid (sizes, spacings, origins, directions within the tolerances
// of a file's rounding)? The volumes of a 4D sequence must; motion tracking compares its two.

#include "MeshSegCoreExport.h"
#include "MeshSegImageForward.h"

#include <string>

namespace meshseg {

/// Spacings within 1e-4 of each other (relative), origins within 1e-3 of the smallest spacing,
/// direction cosines within 1e-5. What differs first is named in \p difference.
MESHSEGCORE_EXPORT bool SameImageGeometry(const FloatImage3& a, const FloatImage3& b, std::string* difference = nullptr);

} // namespace meshseg
