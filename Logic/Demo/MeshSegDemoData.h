#pragma once
// The built-in demo data set (`meshseg demo-data DIR`): the three phantoms of MeshSegPhantoms.h
// written as files other tools open (NRRD volumes, VTK ground truth meshes, OBJ start spheres),
// with a MANIFEST.txt that says what each file is.

#include "MeshSegDemoExport.h"

#include <functional>
#include <string>
#include <vector>

namespace meshseg {

/// Write the demo data into \p folder (created when missing). Returns the written file names
/// (relative to the folder). \p progress hears the fraction done after each phantom (an exception
/// from it stops the writing; the folder then holds no manifest). Throws FileError when the folder
/// cannot be written.
MESHSEGDEMO_EXPORT std::vector<std::string> WriteDemoData(const std::string& folder,
                                                          const std::function<void(double)>& progress = {});

/// Does \p folder hold the whole demo data (its manifest is written last)?
MESHSEGDEMO_EXPORT bool HasDemoData(const std::string& folder);

/// What MeshStudio's --demo opens: the brain MR and its start sphere, relative to the folder.
struct DemoDataStart
{
  std::string volume, mesh;
};
MESHSEGDEMO_EXPORT DemoDataStart DemoDataStartFiles();

} // namespace meshseg
