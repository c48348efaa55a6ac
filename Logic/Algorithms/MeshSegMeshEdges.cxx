#include "MeshSegMeshEdges.h"

#include "MeshSegEdgeBox.h"
#include "MeshSegEdgeClassification.h"
#include "MeshSegTransforms.h"

#include <itkImage.h>

#include <algorithm>
#include <cstdio>

namespace meshseg {

MeshEdges DetectMeshEdges(const FloatImage3& image, const SurfaceMesh& mesh, const EdgeDetectionSettings& settings,
                          const std::function<void(const char*)>& stage)
{
  MeshEdges edges;
  edges.box = EdgeDetectionBox(mesh, image);
  stage("edge detection");
  const DetectedEdges detected = DetectEdges(&image, edges.box, settings, [&stage](int, int) { stage("edge detection"); });
  stage("edge classification");
  const auto size = image.GetLargestPossibleRegion().GetSize();
  const std::vector<uint32_t> classes = ClassifyEdges(detected, { size[0], size[1], size[2] });
  edges.voxels.resize(detected.voxels.size());
  for (size_t e = 0; e < edges.voxels.size(); ++e)
  {
    const auto& g = detected.gradients[e];
    const auto code = EncodeEdgeDirection({ g[0], g[1], g[2] });
    edges.voxels[e] = { detected.voxels[e], { code[0], code[1] }, classes[e] };
  }
  // Sorted by voxel, as FindEdgeVoxel reads them (the detection gives them in that order).
  std::sort(edges.voxels.begin(), edges.voxels.end(), [](const EdgeVoxel& a, const EdgeVoxel& b) { return a.voxel < b.voxel; });
  edges.method = detected.method;
  const Vec3 extent = MeshExtent(mesh), centre = MeshCentre(mesh);
  edges.meshExtent = { extent[0], extent[1], extent[2] };
  edges.meshCentre = { centre[0], centre[1], centre[2] };
  char text[160];
  std::snprintf(text, sizeof(text), " kernel=%g sigma=%g", settings.kernelSize, settings.sigma);
  edges.description = detected.method + text;
  if (detected.method == "log")
  {
    std::snprintf(text, sizeof(text), " zc=%g", settings.zeroCrossingThreshold);
    edges.description += text;
  }
  return edges;
}

} // namespace meshseg
