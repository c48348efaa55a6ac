#include "qMeshSegEditSettings.h"

#include <algorithm>
#include <cmath>

const char* qMeshSegEditSettings::transformName() const
{
  switch (this->CurrentMode)
  {
    case Mode::Translate: return "translate";
    case Mode::Rotate: return "rotate";
    case Mode::Scale: return "scale";
    default: return "";
  }
}

meshseg::DeformationSettings qMeshSegEditSettings::deformationSettings() const
{
  meshseg::DeformationSettings settings;
  settings.kernelSize = this->KernelSize;
  settings.method = this->CurrentMode == Mode::NormalsDeformation ? meshseg::DeformationMethod::Normals
                                                                  : meshseg::DeformationMethod::Simple;
  settings.attenuation = this->AttenuationFunction;
  settings.stickyEdges = this->Sticky;
  settings.autoSmooth = this->AutoSmooth;
  return settings;
}

void qMeshSegEditSettings::setMode(Mode mode)
{
  if (mode == this->CurrentMode)
    return;
  this->CurrentMode = mode;
  if (!this->isDeformationMode())
    this->clearCentre();
  emit this->modeChanged(mode);
}

void qMeshSegEditSettings::setKernelSize(double millimetres)
{
  if (!std::isfinite(millimetres))
    return;
  this->setKernelFollowsMesh(false);
  millimetres = std::clamp(millimetres, MinimumKernelSize, MaximumKernelSize);
  if (millimetres == this->KernelSize)
    return;
  this->KernelSize = millimetres;
  emit this->kernelSizeChanged(millimetres);
}

void qMeshSegEditSettings::setAutomaticKernelSize(double millimetres)
{
  if (!this->KernelFollows || !std::isfinite(millimetres))
    return;
  // To the tenth of a millimetre the slider and the spin box show.
  millimetres = std::clamp(std::round(millimetres * 10.0) / 10.0, MinimumKernelSize, MaximumKernelSize);
  if (millimetres == this->KernelSize)
    return;
  this->KernelSize = millimetres;
  emit this->kernelSizeChanged(millimetres);
}

void qMeshSegEditSettings::setAttenuation(meshseg::Attenuation attenuation)
{
  if (attenuation == this->AttenuationFunction)
    return;
  this->AttenuationFunction = attenuation;
  emit this->deformationOptionsChanged();
}

void qMeshSegEditSettings::setStickyEdges(bool on)
{
  if (on == this->Sticky)
    return;
  this->Sticky = on;
  emit this->deformationOptionsChanged();
}

void qMeshSegEditSettings::setAutoSmooth(bool on)
{
  if (on == this->AutoSmooth)
    return;
  this->AutoSmooth = on;
  emit this->deformationOptionsChanged();
}

void qMeshSegEditSettings::setCentre(int axis, int index, const std::array<double, 3>& position)
{
  this->Clicked = Centre{ axis, index, position };
  emit this->centreChanged();
}

void qMeshSegEditSettings::clearCentre()
{
  if (!this->Clicked)
    return;
  this->Clicked.reset();
  emit this->centreChanged();
}

void qMeshSegEditSettings::setKernelFollowsMesh(bool on)
{
  if (on == this->KernelFollows)
    return;
  this->KernelFollows = on;
  emit this->kernelFollowsMeshChanged(on);
}

void qMeshSegEditSettings::setPlacingSphere(bool on)
{
  if (on == this->PlacingSphere)
    return;
  if (on)
    this->setGrowing(false);
  this->PlacingSphere = on;
  emit this->placingSphereChanged(on);
}

void qMeshSegEditSettings::setGrowing(bool on)
{
  if (on == this->Growing)
    return;
  if (on)
    this->setPlacingSphere(false);
  this->Growing = on;
  emit this->growingChanged(on);
}

void qMeshSegEditSettings::toggleFace(int face, bool add)
{
  if (face < 0)
    return;
  // A second click removes a mark; a plain click on an unmarked triangle marks it alone, a
  // shift+click adds it to the others.
  if (this->Marked.count(face))
    this->Marked.erase(face);
  else
  {
    if (!add)
      this->Marked.clear();
    this->Marked.insert(face);
  }
  emit this->marksChanged();
}

void qMeshSegEditSettings::setInterpolationVertex(int vertex)
{
  this->InterpolationVertex = vertex;
  emit this->marksChanged();
}

void qMeshSegEditSettings::clearMarks()
{
  if (this->Marked.empty() && this->InterpolationVertex < 0)
    return;
  this->Marked.clear();
  this->InterpolationVertex = -1;
  emit this->marksChanged();
}
