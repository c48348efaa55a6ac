#include "MeshSegPolyDataConversion.h"

#include "MeshSegErrors.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTriangleFilter.h>

#include <cmath>
#include <stdexcept>

namespace meshseg {

namespace {

void FillPointsAndNormals(const SurfaceMesh& mesh, vtkPoints* points, vtkDoubleArray* normals)
{
  const vtkIdType n = static_cast<vtkIdType>(mesh.n_vertices());
  points->SetNumberOfPoints(n);
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(n);
  const bool hasNormals = mesh.has_vertex_normals();
  for (const auto vh : mesh.vertices())
  {
    points->SetPoint(vh.idx(), mesh.point(vh).data());
    const SurfaceMesh::Normal normal = hasNormals ? mesh.normal(vh) : SurfaceMesh::Normal(0, 0, 0);
    normals->SetTypedTuple(vh.idx(), normal.data());
  }
  points->Modified();
  normals->Modified();
}

} // namespace

vtkSmartPointer<vtkPolyData> SurfaceMeshToPolyData(const SurfaceMesh& mesh)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> normals;
  normals->SetName("Normals");
  FillPointsAndNormals(mesh, points, normals);

  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfValues(static_cast<vtkIdType>(mesh.n_faces()) + 1);
  connectivity->SetNumberOfValues(3 * static_cast<vtkIdType>(mesh.n_faces()));
  vtkIdType f = 0;
  for (const auto fh : mesh.faces())
  {
    offsets->SetValue(f, 3 * f);
    vtkIdType corner = 0;
    for (const auto vh : mesh.fv_range(fh))
      connectivity->SetValue(3 * f + corner++, vh.idx());
    ++f;
  }
  offsets->SetValue(f, 3 * f);
  vtkNew<vtkCellArray> polys;
  polys->SetData(offsets, connectivity);

  auto polyData = vtkSmartPointer<vtkPolyData>::New();
  polyData->SetPoints(points);
  polyData->SetPolys(polys);
  polyData->GetPointData()->SetNormals(normals);
  return polyData;
}

void UpdatePolyDataPoints(const SurfaceMesh& mesh, vtkPolyData* polyData)
{
  if (!polyData || !polyData->GetPoints() ||
      polyData->GetNumberOfPoints() != static_cast<vtkIdType>(mesh.n_vertices()))
    throw std::invalid_argument("UpdatePolyDataPoints: the polydata does not have the mesh's vertices");
  auto* normals = vtkDoubleArray::SafeDownCast(polyData->GetPointData()->GetNormals());
  vtkNew<vtkDoubleArray> newNormals;
  if (!normals)
  {
    newNormals->SetName("Normals");
    polyData->GetPointData()->SetNormals(newNormals);
    normals = newNormals;
  }
  FillPointsAndNormals(mesh, polyData->GetPoints(), normals);
  polyData->Modified();
}

SurfaceMesh PolyDataToSurfaceMesh(vtkPolyData* input, const std::string& origin, MeshCheckReport* report)
{
  if (!input || !input->GetPoints() || input->GetNumberOfPoints() == 0)
    throw DataError(origin + ": no vertices");
  const vtkIdType numberOfPoints = input->GetNumberOfPoints();
  for (vtkIdType i = 0; i < numberOfPoints; ++i)
  {
    double p[3];
    input->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw DataError(origin + ": vertex " + std::to_string(i) + " has a non-finite coordinate");
  }
  for (vtkCellArray* cells : { input->GetPolys(), input->GetStrips() })
  {
    if (!cells)
      continue;
    auto it = vtk::TakeSmartPointer(cells->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      vtkIdType size;
      const vtkIdType* ids;
      it->GetCurrentCell(size, ids);
      for (vtkIdType i = 0; i < size; ++i)
        if (ids[i] < 0 || ids[i] >= numberOfPoints)
          throw DataError(origin + ": face " + std::to_string(it->GetCurrentCellId()) + " refers to vertex " +
                          std::to_string(ids[i]) + ", but there are " + std::to_string(numberOfPoints) +
                          " vertices");
    }
  }

  // Only surfaces count: drop vertices and lines before triangulating.
  vtkNew<vtkPolyData> surface;
  surface->SetPoints(input->GetPoints());
  surface->SetPolys(input->GetPolys());
  surface->SetStrips(input->GetStrips());
  vtkNew<vtkTriangleFilter> triangulate;
  triangulate->SetInputData(surface);
  triangulate->PassVertsOff();
  triangulate->PassLinesOff();
  triangulate->Update();
  vtkPolyData* triangles = triangulate->GetOutput();

  std::vector<std::array<double, 3>> points(static_cast<size_t>(triangles->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < triangles->GetNumberOfPoints(); ++i)
    triangles->GetPoint(i, points[i].data());
  std::vector<std::array<int64_t, 3>> faces;
  faces.reserve(static_cast<size_t>(triangles->GetNumberOfPolys()));
  auto it = vtk::TakeSmartPointer(triangles->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType size;
    const vtkIdType* ids;
    it->GetCurrentCell(size, ids);
    if (size == 3)
      faces.push_back({ ids[0], ids[1], ids[2] });
  }
  return BuildSurfaceMesh(points, faces, origin, report);
}

} // namespace meshseg
