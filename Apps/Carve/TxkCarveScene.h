// The pieces of a carved-head scene, shared by txk-carve and the demo gallery (so the gallery's
// regression images show exactly what the app renders).
#ifndef TxkCarveScene_h
#define TxkCarveScene_h

#include "vtkSmartPointer.h"

#include <string>

class vtkImageData;
class vtkImplicitFunction;
class vtkPiecewiseFunction;
class vtkPolyData;
class vtkRenderWindow;
class vtkTxkProceduralTexture;

namespace txkcarve
{
/// The MNI "Colin 27" T1 head from Debian's mricron-data.
constexpr const char* DefaultHeadFile = "/usr/share/mricron/templates/ch2.nii.gz";

/// A NIfTI volume (vtkNIFTIImageReader); nullptr and *error when it cannot be read or is empty.
vtkSmartPointer<vtkImageData> ReadVolume(const std::string& path, std::string* error);

/// The volume smoothed by a Gaussian of `sigma` voxels (an MRI's noise otherwise speckles the
/// rendered skin).
vtkSmartPointer<vtkImageData> Smooth(vtkImageData* volume, double sigma);

/// The 3D Shepp-Logan phantom (Yu-Ye-Wang contrast), n^3 voxels spanning +-100 mm, each the
/// mean of 2x2x2 point samples.
vtkSmartPointer<vtkImageData> MakePhantom(int n);

/// "wood" or "marble" (nullptr for anything else), placed in the volume's physical coordinates:
/// one texture unit is 100 physical units (mm for a head) about the volume's centre.
vtkSmartPointer<vtkTxkProceduralTexture> MakeMaterial(const std::string& name, vtkImageData* volume);

/// Opacity 0 below `low`, rising linearly to `opacity` at `high`.
vtkSmartPointer<vtkPiecewiseFunction> MakeOpacityRamp(double low, double high, double opacity);

/// For the Yu-Ye-Wang phantom: empty space and ventricles (0) transparent, brain (0.2) faint,
/// the tumours (0.3, 0.4) dense and the skull (1) opaque, so a cut shows the tumours inside.
vtkSmartPointer<vtkPiecewiseFunction> MakePhantomOpacity();

/// Cuts away the quadrant of the volume's left half (x below the centre) above its centre
/// (z above the centre), through the whole depth: two perpendicular cut faces.
vtkSmartPointer<vtkImplicitFunction> MakeCutAway(vtkImageData* volume);

/// Camera placements used by the scenes: the volume's centre seen from the front-left-above
/// (FrontLeft), or from the front-right (FrontRight), at a fixed distance from its bounds.
enum class View
{
  FrontLeft,
  FrontRight
};

/// Adds a renderer showing an RGBA volume (vtkTxkCarveVolume's output) with the GPU ray caster,
/// IndependentComponents off, a fixed sample distance and shading.
void AddVolumeRenderer(vtkRenderWindow* window, vtkImageData* rgba, View view, double zoom = 1.0);

/// Adds a renderer showing a surface coloured directly by its active point scalars (RGBA bytes,
/// e.g. vtkTxkApplySolidTexture's "SolidTextureColor").
void AddSurfaceRenderer(vtkRenderWindow* window, vtkPolyData* surface, View view);
}

#endif
