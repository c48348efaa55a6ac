#pragma once
// Volume files through ITK: NRRD (.nrrd, .nhdr), NIfTI (.nii, .nii.gz), MetaImage (.mha, .mhd) and
// DICOM series (a folder, read with GDCM). 4D data: a 4D NRRD/NIfTI (fourth axis, or a
// multi-component "list" axis), or a list of 3D files. Voxels are read as float; the file's
// component type is reported so that saving writes it again.

#include "MeshSegImageForward.h"
#include "MeshSegMRMLExport.h"

#include <map>
#include <string>
#include <vector>

namespace meshseg {

struct LoadedVolume
{
  FloatImage3Pointer image;
  std::string componentType; ///< ITK's name of the file's pixel component type, e.g. "short"
};

/// Read a 3D volume file or a DICOM series folder (its first series). Throws FileError (missing,
/// unreadable) or DataError (corrupt, empty, 4D with more than one volume).
MESHSEGMRML_EXPORT LoadedVolume ReadVolume(const std::string& path);

/// How many 3D volumes a file holds (1 for a 3D file), from its header only; a DICOM folder is 1.
/// Throws as ReadVolumeSeries does for a file it cannot read.
MESHSEGMRML_EXPORT size_t CountVolumesInFile(const std::string& path);

/// The text fields of a volume file's header, from the header only: NRRD's key:=value pairs under
/// their keys (e.g. a .seg.nrrd's "Segment0_Name"), and what ITK reads of the format's own fields.
/// Throws as ReadVolumeSeries does for a file it cannot read.
MESHSEGMRML_EXPORT std::map<std::string, std::string> ReadVolumeFields(const std::string& path);

/// Read every 3D volume of a 4D file, in file order. A 3D file gives one volume.
MESHSEGMRML_EXPORT std::vector<LoadedVolume> ReadVolumeSeries(const std::string& path);

/// Write a 3D volume, converting voxels to componentType (rounded and clamped for integer types).
/// Single-file formats only (.nrrd, .nii, .nii.gz, .mha), written through a temporary file.
MESHSEGMRML_EXPORT void WriteVolume(const FloatImage3* image, const std::string& componentType,
                                    const std::string& path);

/// Write volumes of one geometry as a 4D file (.nrrd, .nii, .nii.gz, .mha); the fourth axis has
/// spacing 1 and origin 0.
MESHSEGMRML_EXPORT void WriteVolumeSeries(const std::vector<const FloatImage3*>& images,
                                          const std::string& componentType, const std::string& path);

/// Throws DataError unless the image exists, has voxels, all of them finite (a NaN voxel would
/// silently break edge detection), positive finite spacing and an orthonormal direction.
/// \p what names it in the message.
MESHSEGMRML_EXPORT void ValidateImage(const FloatImage3* image, const std::string& what);

/// Component types WriteVolume can write.
MESHSEGMRML_EXPORT bool IsWritableComponentType(const std::string& componentType);

/// The smallest component type that stores each of \p values exactly, and 0 ("unsigned_char",
/// "short", "unsigned_short", "int", else "float"): the type of a labelmap with these labels.
MESHSEGMRML_EXPORT std::string LabelComponentType(const std::vector<double>& values);

} // namespace meshseg
