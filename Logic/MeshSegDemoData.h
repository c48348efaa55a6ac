#pragma once
// The built-in demo data set (`meshseg demo-data DIR`): the three phantoms of MeshSegPhantoms.h
// written as files other tools open (NRRD volumes, VTK ground truth meshes, OBJ start spheres),
// with a MANIFEST.txt that says what each file is.

#include "MeshSegLogicExport.h"

#include <string>
#include <vector>

namespace meshseg {

/// Write the demo data into \p folder (created when missing). Returns the written file names
/// (relative to the folder). Throws FileError when the folder cannot be written.
MESHSEGLOGIC_EXPORT std::vector<std::string> WriteDemoData(const std::string& folder);

} // namespace meshseg
