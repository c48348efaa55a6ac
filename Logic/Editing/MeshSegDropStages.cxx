#include "MeshSegDropStages.h"

#include "MeshSegAreaRefinement.h"
#include "MeshSegStickyEdges.h"

#include <algorithm>
#include <memory>

namespace meshseg {

namespace {

/// Splitting an edge keeps the surface's shape, but a fold between neighbouring triangles, which
/// no test of pairs that share a vertex sees, becomes an intersection of triangles that no longer
/// share one. The refined area is tested as it was at the press; the drag is then restored.
bool RefinementShowsAFold(SurfaceMesh& refined, const DeformationFrame& frame, const Vec3& vector,
                          SelfIntersectionFinder& finder)
{
  ApplyDeformation(frame, Vec3(0.0, 0.0, 0.0), refined);
  const bool fold = finder.CountChanged(refined, FacesAroundVertices(refined, frame.vertices), 1) > 0;
  ApplyDeformation(frame, vector, refined);
  return fold;
}

} // namespace

DropStagesResult RunDropStages(SurfaceMesh& m, MeshTransaction& transaction, DeformationFrame& frame,
                               const Vec3& dropVector, const DropContext& context)
{
  const DeformationSettings settings = frame.settings;
  DropStagesResult result;
  Vec3 vector = dropVector;
  // The stages run on the edited mesh, or on a refined copy of it (a topology change).
  std::unique_ptr<SurfaceMesh> refined;
  SurfaceMesh* work = &m;
  const double pressEdgeLength = settings.keepResolution ? MedianAreaEdgeLength(frame) : 0.0;
  if (pressEdgeLength > 0.0)
  {
    context.stage("refinement");
    // The area's edge length at the press, but not finer than k / 8: the next area of this size
    // then holds some hundred vertices, without refining a fine start mesh further and further.
    auto copy = std::make_unique<SurfaceMesh>(m);
    DeformationFrame refinedFrame = frame;
    const int splits =
      RefineDeformationArea(*copy, refinedFrame, vector, std::max(pressEdgeLength, settings.kernelSize / 8.0));
    if (splits > 0 && (!context.guard || !RefinementShowsAFold(*copy, refinedFrame, vector, context.finder)))
    {
      result.refinementSplits = splits;
      frame = std::move(refinedFrame);
      refined = std::move(copy);
      work = refined.get();
    }
  }
  // Normals of the moved region for Sticky Edges, the one stage that reads them (the smoothing
  // and the guard read positions; the commit updates the normals of everything moved). A
  // refined copy is not the edited mesh, so it is updated whole (once per drop).
  auto updateNormals = [&](const std::vector<int>& moved) {
    if (refined)
      refined->update_normals();
    else
      context.updateNormals(moved);
  };
  // With guardEachStage the drag and each stage pass the guard on their own; without, they run
  // unguarded and return what they moved, for one check of the end result.
  const Vec3 fullVector = vector;
  auto runStages = [&](bool guardEachStage) {
    std::vector<int> changed = frame.vertices;
    if (guardEachStage)
    {
      context.stage("guard");
      const auto guarded = GuardSelfIntersections(
        *work, frame.vertices, [&](double s) { ApplyDeformation(frame, fullVector * s, *work); }, context.finder);
      result.selfIntersectionsPrevented = guarded.prevented;
      result.scaledTo = guarded.scaledTo;
      vector = fullVector * guarded.scaledTo;
    }
    if (settings.stickyEdges)
    {
      updateNormals(frame.vertices);
      const EdgeSource edges = context.edges();
      context.stage("sticky edges");
      const StickyEdgesResult sticky =
        ApplyStickyEdges(*work, frame, frame.centre + vector, *edges.voxels, *edges.image);
      if (!refined) // a refined drop keeps the whole meshes instead
        for (size_t i = 0; i < sticky.moved.size(); ++i)
          transaction.KeepBefore(sticky.moved[i], sticky.before[i]);
      if (guardEachStage && context.guard && !sticky.moved.empty())
      {
        context.stage("guard");
        result.selfIntersectionsPrevented |=
          GuardMovedVertices(*work, sticky.moved, sticky.before, context.finder).prevented;
      }
      changed.insert(changed.end(), sticky.moved.begin(), sticky.moved.end());
      result.snapped = static_cast<int>(sticky.snapped.size());
      result.gradientDirection = sticky.gradientDirection;
    }
    if (settings.autoSmooth) // sec. 4.15.1, alg. 4.18: only the area's vertices, all in the step already
    {
      context.stage("smoothing");
      std::vector<Vec3> before(frame.vertices.size());
      for (size_t i = 0; i < before.size(); ++i)
        before[i] = work->point(SurfaceMesh::VertexHandle(frame.vertices[i]));
      const AutoSmoothingResult smoothing = SmoothSharpVertices(*work, frame.vertices, settings.smoothing, context.smoother);
      result.smoothingPasses = smoothing.passes;
      if (guardEachStage && context.guard && !frame.vertices.empty())
      {
        context.stage("guard");
        result.selfIntersectionsPrevented |= GuardMovedVertices(*work, frame.vertices, before, context.finder).prevented;
      }
    }
    return changed;
  };
  if (!context.guard)
    runStages(false);
  else
  {
    context.stage("guard");
    const std::vector<int> changed = runStages(false);
    if (context.finder.CountChanged(*work, FacesAroundVertices(*work, changed), 1) > 0)
    {
      ApplyDeformation(frame, fullVector, *work); // the area as dropped (the snaps stay in it)
      result.gradientDirection.reset();
      runStages(true);
    }
  }
  if (refined)
    transaction.ReplaceMesh(std::move(refined));
  return result;
}

} // namespace meshseg
