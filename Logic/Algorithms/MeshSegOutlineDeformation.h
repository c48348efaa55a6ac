#pragma once
// An outline drawn on a slice (beyond the thesis: a drag generalised from a point to a curve; the
// anchors are MITK's 3D interpolation and 3D Slicer's Fill between slices, which need outlines on
// many slices, where here one outline moves the whole surface around it).
//
// 1. Match (MatchOutline): the drawn polyline, projected onto the slice, is matched with the
//    mesh's cut there (sec. 4.6), with the cut loop nearest to it. A closed outline takes the
//    whole loop: both by arc length, in the same orientation, at the cyclic shift that fits best.
//    An open line replaces the arc of the loop between the loop's points nearest to its two ends
//    (of the two arcs, the one nearer the line), by arc length; the rest of the cut stays.
// 2. Constraints: both ends of the edge a cut point lies on move by its displacement, so that the
//    new cut passes through its target; a vertex shared by several gets their mean. The cut points
//    that stay (the rest of an open line's loop, the other loops) hold their edges' ends.
// 3. Spread (SpreadOutlineMotion): the area is every vertex within edge-path distance k of a moving
//    constrained vertex (MeshSegDeformationArea.h, many seeds). Over it the constraints are
//    interpolated harmonically (the membrane: the graph Laplacian of the area, the constrained
//    vertices fixed, free at the area's border; conjugate gradients), and the result is attenuated
//    with the distance to the curve by the kernel's function (eq. 4.5 to 4.8): the cut follows
//    the line, and the surface around it follows with the falloff of a drag, as one smooth field.
//
// In:  a mesh, its cut with the slice, the plane, the drawn points. Out: the displacement of each
// area vertex (the caller applies it through the self-intersection guard).

#include "MeshSegAlgorithmsExport.h"
#include "MeshSegAttenuation.h"
#include "MeshSegDeformationArea.h"
#include "MeshSegSliceCut.h"
#include "MeshSegSlicePlane.h"
#include "MeshSegSurfaceMesh.h"

#include <vector>

namespace meshseg {

struct OutlineMatch
{
  int polyline = -1;              ///< the cut loop the outline replaces (part of)
  std::vector<Vec3> displacement; ///< per cut point (SliceCut::points), zero for those that stay
  int matched = 0;                ///< cut points that move with the line
  double largestMove = 0.0;       ///< mm
};

/// Throws std::invalid_argument for fewer than 2 points (3 closed), a point that is not finite, a
/// line of no length, a slice the mesh does not cross, or an open line whose two ends meet the
/// same point of the cut.
MESHSEGALGORITHMS_EXPORT OutlineMatch MatchOutline(const SliceCut& cut, const SlicePlane& plane,
                                                   const std::vector<Vec3>& outline, bool closed);

struct OutlineSpreadSettings
{
  double kernelSize = 0.0; ///< k, mm: how far beyond the curve the surface follows
  Attenuation attenuation = Attenuation::Gauss;
  double strength = 1.0;   ///< the share of the displacement applied, in [0, 1] (a propagation's weight)
};

struct OutlineField
{
  std::vector<int> vertices;
  std::vector<Vec3> displacements; ///< per entry of vertices
  int constrained = 0;             ///< vertices held by the cut
};

/// Throws std::invalid_argument for a kernel <= 0 or a strength outside [0, 1].
MESHSEGALGORITHMS_EXPORT OutlineField SpreadOutlineMotion(const SurfaceMesh& mesh, const SliceCut& cut,
                                                          const OutlineMatch& match,
                                                          const OutlineSpreadSettings& settings,
                                                          DeformationAreaFinder& finder);

} // namespace meshseg
