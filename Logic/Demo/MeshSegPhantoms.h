#pragma once
// Synthetic phantoms with ground truth, generated deterministically (no download): the built-in
// demo data and the test data. Each is an analytic scene sampled at voxel centres; the ground
// truth labelmap marks the voxels whose centre lies inside a structure, and the ground truth
// meshes are icospheres (level 5) mapped onto the same analytic surfaces.
//
// - BrainTumour (3D): MR-like, anisotropic voxels 0.9 x 0.9 x 2 mm, two touching ellipsoids of
//   different brightness and a star-shaped tumour with a diffuse (tanh) border, a smooth bias
//   field and Gaussian noise.
// - BeatingVentricle (3D+T): a left-ventricle-like cavity inside a myocardial shell, beating over
//   the time points, 10 thick slices 11 mm apart (as the thesis' data set 3); each slice averages
//   the scene over its thickness (partial volume).
// - MultiModal (3D+M): one anatomy as CT-like, T2-MR-like (inverted contrast) and PET-like
//   (blurred, 4 x 4 x 2 voxel blocks, signal-dependent noise) volumes on one voxel grid.
// Noise comes from a fixed-seed std::mt19937 through our own Box-Muller transform, so the
// voxels are the same on every platform.

#include "MeshSegImageForward.h"
#include "MeshSegDemoExport.h"
#include "MeshSegSurfaceMesh.h"

#include <string>
#include <vector>

class vtkMeshSegScene;
class vtkMRMLVolumeSequenceNode;

namespace meshseg {

struct PhantomStructure
{
  std::string name;
  int label = 0;       ///< voxel value of the structure in the labelmap
  SurfaceMesh surface; ///< closed ground truth surface (mm, LPS)
};

/// One volume of a phantom with its ground truth.
struct PhantomFrame
{
  std::string indexValue;   ///< "0.00" (s) for time points, the modality name otherwise
  FloatImage3Pointer image; ///< intensities
  FloatImage3Pointer labelmap;
  std::vector<PhantomStructure> structures;
};

struct Phantom
{
  std::string name;          ///< file name stem, e.g. "mr_brain"
  std::string kind;          ///< "3d", "time" or "modality"
  std::string componentType; ///< pixel type the intensities are saved as
  std::string target;        ///< the structure a user would segment
  std::vector<PhantomFrame> frames;
};

/// The brain phantom's name (its files in the demo data start with it).
inline constexpr const char* BrainPhantomName = "mr_brain";
MESHSEGDEMO_EXPORT Phantom MakeBrainTumourPhantom();
/// \param timePoints number of time points in [1, 100]; one heart beat spans them all.
MESHSEGDEMO_EXPORT Phantom MakeBeatingVentriclePhantom(int timePoints = 25);
MESHSEGDEMO_EXPORT Phantom MakeMultiModalPhantom();

/// The phantom's frames as volume nodes (named `<name>_<i>`, sharing the phantom's images) and one
/// sequence node (time points or modalities) in the scene.
MESHSEGDEMO_EXPORT vtkMRMLVolumeSequenceNode* AddPhantomSequence(vtkMeshSegScene* scene, const Phantom& phantom);

} // namespace meshseg
