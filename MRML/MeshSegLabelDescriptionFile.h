#pragma once
// ITK-SNAP's label description file, the names and colours of a plain labelmap's labels: comment
// lines starting with '#', then one line per label,
//     IDX  -R-  -G-  -B-  -A--  VIS MSH  "LABEL"
// (label value; red, green, blue 0..255; opacity 0..1; visible 0 or 1; visible in the 3D view 0
// or 1; the name in double quotes). Label 0 is the background ("Clear Label").

#include "MeshSegMRMLExport.h"

#include <array>
#include <string>
#include <vector>

namespace meshseg {

struct LabelDescription
{
  int value = 0;
  std::array<int, 3> rgb{ { 0, 0, 0 } }; ///< 0..255
  double opacity = 1.0;
  bool visible = true;
  bool meshVisible = true;
  std::string name;
};

/// The label file that goes with a labelmap when none is named: the labelmap's name with its
/// extension replaced by ".label.txt" ("seg.nii.gz" -> "seg.label.txt").
MESHSEGMRML_EXPORT std::string LabelDescriptionPathFor(const std::string& labelmapPath);

/// Throws FileError (missing, unreadable) or DataError naming the line that is wrong (a field that
/// is missing or out of range, a name without quotes, a label listed twice).
MESHSEGMRML_EXPORT std::vector<LabelDescription> ReadLabelDescriptionFile(const std::string& path);

/// Writes ITK-SNAP's header, the background line and \p labels through a temporary file. Throws
/// std::invalid_argument for a value out of range or a name with a line break.
MESHSEGMRML_EXPORT void WriteLabelDescriptionFile(const std::vector<LabelDescription>& labels, const std::string& path);

} // namespace meshseg
