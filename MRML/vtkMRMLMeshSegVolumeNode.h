#pragma once
// A 3D image in the scene: float voxels for the algorithms, with ITK's geometry (spacing, origin,
// direction; physical = origin + direction * (spacing .* index), LPS millimetres). The pixel type
// of the file it came from is remembered so that saving writes that type again.
// ITK headers stay out of this header: include itkImage.h where the image itself is used.

#include "vtkMRMLMeshSegNode.h"

#include "MeshSegImageForward.h"

#include <array>
#include <string>

class MESHSEGMRML_EXPORT vtkMRMLMeshSegVolumeNode : public vtkMRMLMeshSegNode
{
public:
  using ImageType = meshseg::FloatImage3;
  using Vector3 = std::array<double, 3>;
  using Matrix3 = std::array<std::array<double, 3>, 3>;

  static vtkMRMLMeshSegVolumeNode* New();
  vtkTypeMacro(vtkMRMLMeshSegVolumeNode, vtkMRMLMeshSegNode);
  const char* GetNodeTagName() const override { return "Volume"; }
  vtkMRMLMeshSegNode* CreateNodeInstance() const override { return vtkMRMLMeshSegVolumeNode::New(); }

  /// Set the image. Throws DataError for a null or empty image, a spacing that is not positive
  /// and finite, or a direction that is not a rotation (orthonormal). The node keeps the pointer.
  void SetImage(ImageType* image);
  /// The image (nullptr until one is set).
  ImageType* GetImage() const;
  bool HasImage() const;
  /// Throws std::logic_error, naming \p what, when the volume has no image.
  void RequireImage(const char* what) const;

  /// Pixel component type of the source file as ITK names it ("short", "unsigned_char", "float").
  void SetOriginalComponentType(const std::string& itkComponentTypeName);
  const std::string& GetOriginalComponentType() const { return this->OriginalComponentType; }

  std::array<size_t, 3> GetDimensions() const; ///< (i, j, k) voxel counts
  Vector3 GetSpacing() const;
  Vector3 GetOrigin() const;
  Matrix3 GetDirection() const; ///< row-major, columns are the I, J, K axes
  Vector3 IndexToPhysical(const Vector3& continuousIndex) const;
  Vector3 PhysicalToIndex(const Vector3& point) const;
  /// Same voxel grid: dimensions equal, spacing, origin and direction within tolerance.
  bool HasSameGeometry(const vtkMRMLMeshSegVolumeNode* other, std::string* difference = nullptr) const;

  /// Writes the image beside the scene file as NRRD in its original pixel type.
  void WriteXML(vtkXMLDataElement* element, const MeshSegSceneFileContext& context) const override;
  void ReadXML(const vtkXMLDataElement* element, const MeshSegSceneFileContext& context) override;

protected:
  vtkMRMLMeshSegVolumeNode();
  ~vtkMRMLMeshSegVolumeNode() override;

private:
  meshseg::FloatImage3Pointer Image;
  std::string OriginalComponentType = "float";
};
