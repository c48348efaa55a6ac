#pragma once
// File helpers: every writer in the project saves through WriteAtomically so that a crash while
// writing never destroys the last good file.

#include "MeshSegMRMLExport.h"

#include <functional>
#include <string>

namespace meshseg {

/// Lower-case extension including a double one such as ".nii.gz" (".obj", ".nii.gz", "").
MESHSEGMRML_EXPORT std::string FileExtension(const std::string& path);

/// Throws FileError(NotFound) when the path does not exist.
MESHSEGMRML_EXPORT void RequireExistingPath(const std::string& path);

/// Calls write(temporaryPath) with a temporary path in the target's folder that ends in the same
/// extension (writers choose the format by it), then renames it over the target. The temporary
/// file is removed when write throws; the target is untouched then.
MESHSEGMRML_EXPORT void WriteAtomically(const std::string& targetPath,
                                        const std::function<void(const std::string&)>& write);

} // namespace meshseg
