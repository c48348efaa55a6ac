#pragma once
// What a volume header says about its voxel sizes before ITK fills in a default. ITK reads NRRD's
// "nan" spacing ("unknown") and NIfTI's zero or non-finite pixdim ("not given") as 1 mm without a
// word; a segmentation measured in such a volume would be off by the true voxel size.

#include <string>

namespace meshseg {

/// Throws DataError naming the axis when the header of a NRRD (.nrrd, .nhdr) or NIfTI/Analyze
/// (.nii, .nii.gz, .hdr) file leaves the spacing of one of its first three spatial axes unknown.
/// Other formats, and headers this check cannot read (ITK has already parsed them), pass.
void RequireDeclaredSpacing(const std::string& path);

} // namespace meshseg
