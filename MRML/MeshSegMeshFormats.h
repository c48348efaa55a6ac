#pragma once
// Readers and writers of the text and PLY mesh formats. They are our own because the library
// ones lose what a segmentation needs: VTK's OBJ and PLY readers and OpenMesh's writers keep only
// single precision, and VTK's PLY reader crashes on a truncated binary file. Ours read and write
// doubles exactly and turn every malformed file into a DataError naming the file and the place.
// Internal to MRML: use ReadSurfaceMesh / WriteSurfaceMesh (MeshSegMeshIO.h).

#include "MeshSegSurfaceMesh.h"

#include <vtkSmartPointer.h>

#include <string>

class vtkPolyData;

namespace meshseg::formats {

/// OBJ (appendix A.3): "v x y z" and "f i j k ..." with 1-based indices (negative ones count back
/// from the last vertex; "i/t/n" forms are accepted); other statements are ignored.
vtkSmartPointer<vtkPolyData> ReadOBJ(const std::string& path);
/// OFF: "OFF", "nv nf ne", nv vertex lines, nf lines "n i0 .. in-1"; '#' starts a comment.
vtkSmartPointer<vtkPolyData> ReadOFF(const std::string& path);
/// PLY, ASCII or binary (either byte order): element vertex with x, y, z of any scalar type and
/// element face with a list property vertex_indices (or vertex_index); other data is skipped.
vtkSmartPointer<vtkPolyData> ReadPLY(const std::string& path);

/// OBJ or OFF with 17 significant digits.
void WriteOBJ(const SurfaceMesh& mesh, const std::string& path);
void WriteOFF(const SurfaceMesh& mesh, const std::string& path);
/// Binary little-endian PLY with double coordinates.
void WritePLY(const SurfaceMesh& mesh, const std::string& path);

} // namespace meshseg::formats
