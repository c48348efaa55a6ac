#include "MeshSegLabelmap.h"

#include "MeshSegMeshBuilder.h"

#include <itkImage.h>
#include <vtkCellArray.h>
#include <vtkImageStencilData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataToImageStencil.h>

#include <cmath>
#include <stdexcept>

namespace meshseg {

FloatImage3Pointer MeshToLabelmap(const SurfaceMesh& mesh, const FloatImage3& reference)
{
  if (!CheckSurfaceMesh(mesh).closed)
    throw std::invalid_argument("MeshToLabelmap: the mesh is not closed, so it has no inside");
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.n_vertices()));
  for (const auto vh : mesh.vertices())
  {
    const auto& p = mesh.point(vh);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw std::invalid_argument("MeshToLabelmap: vertex " + std::to_string(vh.idx()) + " is not finite");
    itk::Point<double, 3> point;
    for (unsigned d = 0; d < 3; ++d)
      point[d] = p[d];
    itk::ContinuousIndex<double, 3> index;
    reference.TransformPhysicalPointToContinuousIndex(point, index);
    points->SetPoint(vh.idx(), index[0], index[1], index[2]);
  }
  vtkNew<vtkCellArray> triangles;
  for (const auto fh : mesh.faces())
  {
    vtkIdType ids[3];
    int c = 0;
    for (const auto vh : mesh.fv_range(fh))
      ids[c++] = vh.idx();
    triangles->InsertNextCell(3, ids);
  }
  vtkNew<vtkPolyData> polyData;
  polyData->SetPoints(points);
  polyData->SetPolys(triangles);

  const auto dimensions = reference.GetLargestPossibleRegion().GetSize();
  vtkNew<vtkPolyDataToImageStencil> stencil;
  stencil->SetInputData(polyData);
  stencil->SetOutputOrigin(0.0, 0.0, 0.0);
  stencil->SetOutputSpacing(1.0, 1.0, 1.0);
  stencil->SetOutputWholeExtent(0, static_cast<int>(dimensions[0]) - 1, 0, static_cast<int>(dimensions[1]) - 1, 0,
                                static_cast<int>(dimensions[2]) - 1);
  stencil->SetTolerance(0.0);
  stencil->Update();
  vtkImageStencilData* data = stencil->GetOutput();

  auto image = FloatImage3::New();
  image->CopyInformation(&reference);
  image->SetRegions(reference.GetLargestPossibleRegion());
  image->Allocate(true);
  float* voxels = image->GetBufferPointer();
  const size_t nx = dimensions[0], ny = dimensions[1];
  for (int k = 0; k < static_cast<int>(dimensions[2]); ++k)
    for (int j = 0; j < static_cast<int>(dimensions[1]); ++j)
    {
      int iter = 0, r1 = 0, r2 = 0;
      while (data->GetNextExtent(r1, r2, 0, static_cast<int>(nx) - 1, j, k, iter))
        for (int i = r1; i <= r2; ++i)
          voxels[(static_cast<size_t>(k) * ny + j) * nx + i] = 1.0f;
    }
  return image;
}

} // namespace meshseg
