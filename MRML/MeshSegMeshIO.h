#pragma once
// Mesh files: OBJ (the thesis' exchange format, appendix A.3), STL, PLY, OFF, VTK legacy and
// VTK XML polydata (.vtp). Coordinates are millimetres in LPS, as in Slicer's model files.
// Reading triangulates polygons and checks the mesh (MeshSegMeshBuilder.h). Writing goes through a
// temporary file that is renamed over the target.

#include "MeshSegMRMLExport.h"
#include "MeshSegMeshBuilder.h"
#include "MeshSegSurfaceMesh.h"

#include <string>
#include <vector>

namespace meshseg {

/// Extensions accepted by ReadSurfaceMesh and WriteSurfaceMesh.
MESHSEGMRML_EXPORT const std::vector<std::string>& SurfaceMeshFileExtensions();

/// Throws FileError (missing or unreadable file, unknown extension) or DataError (corrupt content,
/// out-of-range indices, non-finite coordinates, non-manifold mesh). Warnings go into the report.
MESHSEGMRML_EXPORT SurfaceMesh ReadSurfaceMesh(const std::string& path, MeshCheckReport* report = nullptr);

/// Throws FileError (cannot write, unknown extension) or DataError (non-finite coordinates).
/// STL stores single precision; OBJ, OFF, PLY, VTK and VTP keep doubles exactly.
MESHSEGMRML_EXPORT void WriteSurfaceMesh(const SurfaceMesh& mesh, const std::string& path);

/// What differs between a mesh file and the mesh: "" when the file holds exactly the mesh's
/// vertices, bit for bit, and its triangles in order (how a written file is checked without
/// building a mesh from it again); else the first difference. An STL file never holds a mesh
/// exactly (single precision, merged vertices). Throws as ReadSurfaceMesh for an unreadable file.
MESHSEGMRML_EXPORT std::string DifferenceToMeshFile(const SurfaceMesh& mesh, const std::string& path);

} // namespace meshseg
