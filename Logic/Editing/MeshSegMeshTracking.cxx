#include "MeshSegMeshTracking.h"

#include "MeshSegItemTasks.h"
#include "MeshSegMeshTransaction.h"
#include "vtkMRMLMeshSegVolumeNode.h"
#include "vtkMRMLVolumeSequenceNode.h"

#include <itkMultiThreaderBase.h>

#include <cmath>
#include <mutex>
#include <stdexcept>
#include <string>

namespace meshseg {

TrackedMesh TrackMeshToItem(const SurfaceMesh& source, const FloatImage3& fixed, const FloatImage3& moving,
                            const MotionTrackingSettings& settings, int item, const std::atomic<bool>& cancel)
{
  const std::vector<Vec3> motion = TrackVertices(fixed, moving, source, settings, &cancel);
  auto tracked = std::make_shared<SurfaceMesh>(source);
  SurfaceMesh& mesh = *tracked;
  TrackedMesh result;
  std::vector<int> vertices(mesh.n_vertices());
  std::vector<Vec3> from(mesh.n_vertices());
  for (const auto v : mesh.vertices())
  {
    const size_t k = static_cast<size_t>(v.idx());
    vertices[k] = v.idx();
    from[k] = mesh.point(v);
    mesh.set_point(v, from[k] + motion[k]);
    result.largestMove = std::max(result.largestMove, motion[k].norm());
    if (!std::isfinite(motion[k][0] + motion[k][1] + motion[k][2]))
      throw std::runtime_error("Track Mesh: the motion to item " + std::to_string(item) +
                               " is not finite; nothing was changed");
  }
  SelfIntersectionFinder finder;
  result.scaledTo = GuardMovedVertices(mesh, vertices, from, finder).scaledTo;
  mesh.update_normals();
  result.mesh = std::move(tracked);
  return result;
}

namespace {

/// ITK's filters with one thread each while the items run on the task threads: a registration on
/// the mesh's box is many calls of filters on small images, each of which cost more to hand out
/// to ITK's thread pool than it gained (BM_TrackMesh, 24 items: 4.5 s on one task thread with
/// ITK's threads, 2.8 s with one; 3.5 and 1.4 s on two task threads). ITK reads the default when
/// a filter is made, so the items' filters take it; a filter another task makes meanwhile (an
/// edge detection in the background) runs on one thread too, with the same result. Trackings on
/// several threads at once (Python threads: the module releases the GIL) share one setting: the
/// first sets it, the last restores what was there before.
std::mutex oneThreadMutex;
int oneThreadUsers = 0;                  // trackings running now
itk::ThreadIdType threadsBeforeTracking = 1; // ITK's default before the first of them

class OneITKThreadPerFilter
{
public:
  OneITKThreadPerFilter()
  {
    const std::lock_guard<std::mutex> lock(oneThreadMutex);
    if (oneThreadUsers++ == 0)
    {
      threadsBeforeTracking = itk::MultiThreaderBase::GetGlobalDefaultNumberOfThreads();
      itk::MultiThreaderBase::SetGlobalDefaultNumberOfThreads(1);
    }
  }
  ~OneITKThreadPerFilter()
  {
    const std::lock_guard<std::mutex> lock(oneThreadMutex);
    if (--oneThreadUsers == 0)
      itk::MultiThreaderBase::SetGlobalDefaultNumberOfThreads(threadsBeforeTracking);
  }
  OneITKThreadPerFilter(const OneITKThreadPerFilter&) = delete;
  OneITKThreadPerFilter& operator=(const OneITKThreadPerFilter&) = delete;
};

} // namespace

std::vector<TrackedMesh> TrackMeshToItems(const SurfaceMesh& source, const vtkMRMLVolumeSequenceNode& sequence,
                                          int sourceItem, const std::vector<int>& items,
                                          const MotionTrackingSettings& settings, int threads,
                                          const std::function<void()>& progress)
{
  const FloatImage3& fixed = *sequence.GetVolume(sourceItem)->GetImage();
  std::vector<TrackedMesh> carried(items.size());
  const OneITKThreadPerFilter oneThread;
  RunItemTasks(items.size(), threads, progress, [&](size_t i, const std::atomic<bool>& cancel) {
    carried[i] = TrackMeshToItem(source, fixed, *sequence.GetVolume(items[i])->GetImage(), settings, items[i], cancel);
  });
  return carried;
}

} // namespace meshseg
