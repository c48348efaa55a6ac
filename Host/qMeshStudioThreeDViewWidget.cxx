#include "qMeshStudioThreeDViewWidget.h"

#include "qMeshStudioVolumeDisplay.h"
#include "vtkMRMLMeshDisplayNode.h"
#include "vtkMRMLMeshNode.h"
#include "vtkMRMLMeshSegVolumeNode.h"
#include "vtkMeshSegScene.h"

#include <QKeyEvent>
#include <QVTKOpenGLStereoWidget.h>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkImageSlice.h>
#include <vtkImageSliceMapper.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkPlane.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <vtkMath.h>

#include <algorithm>
#include <cmath>
#include <set>

qMeshStudioThreeDViewWidget::qMeshStudioThreeDViewWidget(QWidget* parent)
  : qMeshStudioView(parent)
{
  this->Surface = new qMeshStudioRenderSurface(parent, this);
  this->renderWidget()->setToolTip("3D view: left drag rotates, wheel zooms, middle drag pans");
  this->renderer()->SetBackground(0.12, 0.12, 0.16);
  this->renderer()->SetBackground2(0.35, 0.35, 0.45);
  this->renderer()->GradientBackgroundOn();
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  this->renderWidget()->renderWindow()->GetInteractor()->SetInteractorStyle(style);
  this->renderWidget()->installEventFilter(this);
  // The polydata follows the mesh lazily: asking for it brings it up to date before a render.
  this->Surface->setBeforeRender([this] {
    if (!this->MeshesDirty || !this->Scene)
      return;
    for (auto& [id, actor] : this->MeshActors)
      if (auto* mesh = vtkMRMLMeshNode::SafeDownCast(this->Scene->GetNodeByID(id)))
        vtkPolyDataMapper::SafeDownCast(actor->GetMapper())->SetInputData(mesh->GetPolyData());
    this->MeshesDirty = false;
  });
  for (int a = 0; a < 3; ++a)
  {
    this->Mappers[a] = vtkSmartPointer<vtkImageSliceMapper>::New();
    this->Mappers[a]->SetOrientation(a);
    this->Slices[a] = vtkSmartPointer<vtkImageSlice>::New();
    this->Slices[a]->SetMapper(this->Mappers[a]);
    this->Slices[a]->VisibilityOff();
    this->renderer()->AddViewProp(this->Slices[a]);
  }
  this->ClipPlane = vtkSmartPointer<vtkPlane>::New();
}

qMeshStudioThreeDViewWidget::~qMeshStudioThreeDViewWidget() = default;

QWidget* qMeshStudioThreeDViewWidget::widget() const
{
  return this->renderWidget();
}

void qMeshStudioThreeDViewWidget::setVolume(qMeshStudioVolumeDisplay* display)
{
  const bool first = !this->Display && display;
  this->Display = display;
  for (int a = 0; a < 3; ++a)
  {
    if (display)
    {
      this->Mappers[a]->SetInputData(display->image());
      this->Slices[a]->SetUserMatrix(display->imageToWorld());
      this->Slices[a]->SetProperty(display->property());
    }
    this->Slices[a]->SetVisibility(display && this->PlaneVisible[a]);
  }
  this->updateClipping();
  if (first)
    this->resetCamera();
  this->scheduleRender();
}

void qMeshStudioThreeDViewWidget::setSlice(int axis, int index)
{
  this->Mappers[axis]->SetSliceNumber(index);
  this->updateClipping();
  this->scheduleRender();
}

void qMeshStudioThreeDViewWidget::setPlaneVisible(int axis, bool visible)
{
  this->PlaneVisible[axis] = visible;
  this->Slices[axis]->SetVisibility(this->Display && visible);
  this->scheduleRender();
}

void qMeshStudioThreeDViewWidget::setClipping(int axis, int side)
{
  this->ClipAxis = axis;
  this->ClipSide = side;
  this->updateClipping();
  this->scheduleRender();
}

void qMeshStudioThreeDViewWidget::updateClipping()
{
  const bool clip = this->Display && this->ClipSide != 0;
  if (clip)
  {
    const vtkMRMLMeshSegVolumeNode* volume = this->Display->volume();
    const auto d = volume->GetDirection();
    vtkMRMLMeshSegVolumeNode::Vector3 index{ 0, 0, 0 };
    index[this->ClipAxis] = this->Mappers[this->ClipAxis]->GetSliceNumber();
    const auto origin = volume->IndexToPhysical(index);
    // vtkPlane keeps the side its normal points to.
    const double s = -this->ClipSide;
    this->ClipPlane->SetOrigin(origin[0], origin[1], origin[2]);
    this->ClipPlane->SetNormal(s * d[0][this->ClipAxis], s * d[1][this->ClipAxis], s * d[2][this->ClipAxis]);
  }
  for (auto& [id, actor] : this->MeshActors)
  {
    vtkMapper* mapper = actor->GetMapper();
    mapper->RemoveAllClippingPlanes();
    if (clip)
      mapper->AddClippingPlane(this->ClipPlane);
  }
}

void qMeshStudioThreeDViewWidget::updateMeshes(vtkMeshSegScene* scene)
{
  this->Scene = scene;
  std::set<std::string> present;
  const bool first = this->MeshActors.empty();
  for (vtkMRMLMeshSegNode* node : scene->GetNodesByClass("vtkMRMLMeshNode"))
  {
    auto* mesh = vtkMRMLMeshNode::SafeDownCast(node);
    present.insert(mesh->GetID());
    vtkSmartPointer<vtkActor>& actor = this->MeshActors[mesh->GetID()];
    if (!actor)
    {
      actor = vtkSmartPointer<vtkActor>::New();
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->ScalarVisibilityOff();
      actor->SetMapper(mapper);
      actor->GetProperty()->SetSpecular(0.2);
      this->renderer()->AddActor(actor);
    }
    vtkPolyDataMapper::SafeDownCast(actor->GetMapper())->SetInputData(mesh->GetPolyData());
    const vtkMRMLMeshDisplayNode* display = mesh->GetDisplayNode();
    if (display)
    {
      const auto& c = display->GetColor();
      actor->GetProperty()->SetColor(c[0], c[1], c[2]);
      actor->GetProperty()->SetOpacity(display->GetOpacity());
    }
    actor->SetVisibility(!display || display->GetVisibility3D());
  }
  for (auto it = this->MeshActors.begin(); it != this->MeshActors.end();)
    if (!present.count(it->first))
    {
      this->renderer()->RemoveActor(it->second);
      it = this->MeshActors.erase(it);
    }
    else
      ++it;
  this->MeshesDirty = false;
  this->updateClipping();
  if (first && !this->MeshActors.empty())
    this->resetCamera();
  this->scheduleRender();
}

void qMeshStudioThreeDViewWidget::meshesModified()
{
  this->MeshesDirty = true;
  this->scheduleRender();
}

void qMeshStudioThreeDViewWidget::resetCamera()
{
  vtkCamera* camera = this->renderer()->GetActiveCamera();
  // Seen from the front (anterior, LPS -y), head up, turned 30 degrees towards the patient's left
  // and raised 20 degrees: oblique, so that the three planes and the mesh's depth are seen (a view
  // straight along an axis shows a plane edge-on).
  const double azimuth = vtkMath::RadiansFromDegrees(30.0), elevation = vtkMath::RadiansFromDegrees(20.0);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(std::sin(azimuth) * std::cos(elevation), -std::cos(azimuth) * std::cos(elevation), std::sin(elevation));
  camera->SetViewUp(0, 0, 1);
  camera->OrthogonalizeViewUp();
  // Frame the meshes (with room around them) when there are any, else the volume's planes.
  double bounds[6] = { 1, -1, 1, -1, 1, -1 };
  for (auto& [id, actor] : this->MeshActors)
    if (actor->GetVisibility())
    {
      double b[6];
      actor->GetBounds(b);
      for (int i = 0; i < 3; ++i)
      {
        bounds[2 * i] = bounds[2 * i] > bounds[2 * i + 1] ? b[2 * i] : std::min(bounds[2 * i], b[2 * i]);
        bounds[2 * i + 1] = bounds[2 * i] > bounds[2 * i + 1] ? b[2 * i + 1] : std::max(bounds[2 * i + 1], b[2 * i + 1]);
      }
    }
  if (bounds[0] <= bounds[1])
  {
    for (int i = 0; i < 3; ++i)
    {
      const double middle = 0.5 * (bounds[2 * i] + bounds[2 * i + 1]), half = bounds[2 * i + 1] - bounds[2 * i];
      bounds[2 * i] = middle - half;
      bounds[2 * i + 1] = middle + half;
    }
    this->renderer()->ResetCamera(bounds);
  }
  else
    this->renderer()->ResetCamera();
  this->scheduleRender();
}

bool qMeshStudioThreeDViewWidget::eventFilter(QObject* watched, QEvent* event)
{
  if (watched != this->renderWidget())
    return false;
  // VTK's key bindings (e: exit, w: wireframe, 3: stereo, ...) do not belong to this application.
  if (event->type() == QEvent::KeyPress || event->type() == QEvent::KeyRelease)
  {
    auto* key = static_cast<QKeyEvent*>(event);
    if (key->key() == Qt::Key_R && event->type() == QEvent::KeyPress && key->modifiers() == Qt::NoModifier)
      this->resetCamera();
    return key->key() != Qt::Key_Shift && key->key() != Qt::Key_Control;
  }
  return false;
}
