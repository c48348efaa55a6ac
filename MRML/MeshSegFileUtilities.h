#pragma once
// File helpers: every writer in the project saves through WriteAtomically so that a crash while
// writing never destroys the last good file.

#include "MeshSegMRMLExport.h"

#include <cstddef>
#include <functional>
#include <string>

namespace meshseg {

/// Lower-case extension including a double one such as ".nii.gz" (".obj", ".nii.gz", "").
MESHSEGMRML_EXPORT std::string FileExtension(const std::string& path);

/// Throws FileError(NotFound) when the path does not exist.
MESHSEGMRML_EXPORT void RequireExistingPath(const std::string& path);

/// The most a reader may allocate for one file's content (bytes): readers check what a file declares
/// (voxel counts, point counts) against it before they allocate, so that a small hostile file
/// cannot exhaust memory. Default: half the machine's physical memory.
MESHSEGMRML_EXPORT size_t AllocationLimit();
/// Throws std::invalid_argument for 0.
MESHSEGMRML_EXPORT void SetAllocationLimit(size_t bytes);
/// Throws DataError when \p bytes (what \p what declares) exceeds AllocationLimit().
MESHSEGMRML_EXPORT void RequireAllocation(double bytes, const std::string& what);

/// Writes \p bytes to \p path (which must not exist yet), checking every write and fsyncing the
/// file; throws FileError with the system's reason (a full disk says so).
MESHSEGMRML_EXPORT void WriteBytes(const std::string& path, const std::string& bytes);

/// Calls write(temporaryPath) with a temporary path in the target's folder that ends in the same
/// extension (writers choose the format by it), fsyncs it, gives it the mode of the file it
/// replaces, renames it over the target and fsyncs the folder. A symbolic link as the target is
/// followed: the file it points to is replaced and the link stays. The temporary file is removed
/// when anything fails; the target is untouched then.
MESHSEGMRML_EXPORT void WriteAtomically(const std::string& targetPath,
                                        const std::function<void(const std::string&)>& write);
/// A write killed half way leaves its temporary file behind. Given a file name, the name of the
/// target it was a temporary file of when the process that wrote it is gone; "" otherwise. Each
/// WriteAtomically removes such files of its own target once it has replaced it.
MESHSEGMRML_EXPORT std::string AbandonedTemporaryTarget(const std::string& fileName);

} // namespace meshseg
