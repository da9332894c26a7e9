/**
 * @class   vtkTxkApplySolidTexture
 * @brief   colours any dataset with a solid texture evaluated at its points or cells
 *
 * The texture (any vtkTxkSolidTexture) is evaluated at every point (OutputAssociation POINTS,
 * default) or at every cell's centre, the mean of its points (CELLS). The position is the
 * point itself, or, when ObjectCoordinatesArrayName is set, that 3-component point array (e.g.
 * the "ObjectCoordinates" the texture-map filters produce), so the material can stay attached
 * to a deforming or moved object.
 *
 * Footprint (how much detail to keep): FOOTPRINT_NONE (point sampling), FOOTPRINT_GLOBAL
 * (SampleSpacing for every sample) or FOOTPRINT_EDGE_LENGTH (default; per point the mean length
 * of its adjacent edges, per cell the mean length of its edges, measured in the same
 * coordinates the texture is evaluated at; points on no edge get the mesh's mean edge length).
 * Per point, a piece of a distributed dataset asks its input for one ghost level more than its
 * output was asked for, so that a point on the piece boundary sees all its edges, and removes
 * those ghost cells again from an output asked for none; an input that cannot make ghost cells
 * (a warning says so) needs a Ghost Cells Generator upstream.
 *
 * Output: a shallow copy of the input with the colour array OutputArrayName (default
 * "SolidTextureColor", set as the active scalars): OutputEncoding SRGB_8BIT (default; unsigned
 * char RGBA, colour sRGB-encoded for display) or LINEAR_FLOAT; with ComputeScalar also
 * "SolidTextureScalar" (float).
 * An input array with the output's name is replaced, and loses any role it had (with the name of
 * the input's texture coordinates or normals, the output has none).
 *
 * Bad input (no texture, invalid texture parameters, no points, a NaN or infinite point or
 * object coordinate, a missing or non-3-component object-coordinate array, a negative or
 * non-finite SampleSpacing) gives one error and an empty output. An empty piece of a
 * distributed dataset (a rank holding nothing) is no error: it gives an empty output.
 */
#ifndef vtkTxkApplySolidTexture_h
#define vtkTxkApplySolidTexture_h

#include "vtkDataSetAlgorithm.h"
#include "vtkTxkFiltersProceduralModule.h"

class vtkTxkSolidTexture;

class VTKTXKFILTERSPROCEDURAL_EXPORT vtkTxkApplySolidTexture : public vtkDataSetAlgorithm
{
public:
  static vtkTxkApplySolidTexture* New();
  vtkTypeMacro(vtkTxkApplySolidTexture, vtkDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  virtual void SetTexture(vtkTxkSolidTexture* texture);
  vtkGetObjectMacro(Texture, vtkTxkSolidTexture);
  ///@}

  ///@{
  /// A 3-component point array of texture positions (default empty: the points).
  vtkSetStringMacro(ObjectCoordinatesArrayName);
  vtkGetStringMacro(ObjectCoordinatesArrayName);
  ///@}

  enum FootprintModes
  {
    FOOTPRINT_NONE = 0,
    FOOTPRINT_GLOBAL = 1,
    FOOTPRINT_EDGE_LENGTH = 2
  };
  ///@{
  vtkSetClampMacro(FootprintMode, int, FOOTPRINT_NONE, FOOTPRINT_EDGE_LENGTH);
  vtkGetMacro(FootprintMode, int);
  void SetFootprintModeToNone() { this->SetFootprintMode(FOOTPRINT_NONE); }
  void SetFootprintModeToGlobal() { this->SetFootprintMode(FOOTPRINT_GLOBAL); }
  void SetFootprintModeToEdgeLength() { this->SetFootprintMode(FOOTPRINT_EDGE_LENGTH); }
  ///@}

  ///@{
  /// The footprint for FOOTPRINT_GLOBAL, in the evaluation coordinates' units (default 0).
  vtkSetMacro(SampleSpacing, double);
  vtkGetMacro(SampleSpacing, double);
  ///@}

  enum Associations
  {
    POINTS = 0,
    CELLS = 1
  };
  ///@{
  vtkSetClampMacro(OutputAssociation, int, POINTS, CELLS);
  vtkGetMacro(OutputAssociation, int);
  ///@}

  enum Encodings
  {
    LINEAR_FLOAT = 0,
    SRGB_8BIT = 1
  };
  ///@{
  vtkSetClampMacro(OutputEncoding, int, LINEAR_FLOAT, SRGB_8BIT);
  vtkGetMacro(OutputEncoding, int);
  ///@}

  ///@{
  vtkSetStringMacro(OutputArrayName);
  vtkGetStringMacro(OutputArrayName);
  vtkSetMacro(ComputeScalar, bool);
  vtkGetMacro(ComputeScalar, bool);
  vtkBooleanMacro(ComputeScalar, bool);
  ///@}

  vtkMTimeType GetMTime() override;

protected:
  vtkTxkApplySolidTexture();
  ~vtkTxkApplySolidTexture() override;

  /// No input or a non-dataset one gets an empty output, so the executive names the problem.
  int RequestDataObject(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkTxkSolidTexture* Texture = nullptr;
  char* ObjectCoordinatesArrayName = nullptr;
  int FootprintMode = FOOTPRINT_EDGE_LENGTH;
  double SampleSpacing = 0.0;
  int OutputAssociation = POINTS;
  int OutputEncoding = SRGB_8BIT;
  char* OutputArrayName = nullptr;
  bool ComputeScalar = false;

private:
  /// Whether the samples depend on neighbouring cells (per-point edge-length footprints).
  bool ReadsNeighbourCells() const;

  vtkTxkApplySolidTexture(const vtkTxkApplySolidTexture&) = delete;
  void operator=(const vtkTxkApplySolidTexture&) = delete;
};

#endif
