#pragma once
// Surface mesh <-> vtkPolyData, for VTK file IO and rendering.
// The rendering path builds the polydata once per topology and then only rewrites its points
// (and normals) in place, so a mouse move does not rebuild cells.

#include "MeshSegCoreExport.h"
#include "MeshSegMeshBuilder.h"
#include "MeshSegSurfaceMesh.h"

#include <vtkSmartPointer.h>

#include <string>

class vtkPolyData;

namespace meshseg {

/// Points (double), triangles and point normals of the mesh.
MESHSEGCORE_EXPORT vtkSmartPointer<vtkPolyData> SurfaceMeshToPolyData(const SurfaceMesh& mesh);

/// Overwrite the points and point normals of a polydata made by SurfaceMeshToPolyData from a mesh
/// of the same topology. Throws std::invalid_argument when the vertex counts differ.
MESHSEGCORE_EXPORT void UpdatePolyDataPoints(const SurfaceMesh& mesh, vtkPolyData* polyData);

/// Triangulate the polygons of a polydata (vtkTriangleFilter) and build a validated mesh
/// (BuildSurfaceMesh). Vertices, lines and strips are ignored; cell point ids are checked before
/// anything reads them.
MESHSEGCORE_EXPORT SurfaceMesh PolyDataToSurfaceMesh(vtkPolyData* polyData, const std::string& origin,
                                                     MeshCheckReport* report = nullptr);

} // namespace meshseg
