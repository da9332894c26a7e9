/**
 * @class   vtkTxkTextureMapFilter
 * @brief   what every Texkit texture-coordinate filter has: the output array and its precision
 *
 * Subclasses compute 2-component texture coordinates for the points of any vtkDataSet and store
 * them as the active texture coordinates under TCoordsArrayName, as float or double
 * (OutputPrecision). The input's own active texture coordinates under another name stay in the
 * output as an ordinary point array of that name; an input array with the name of one the filter
 * writes is replaced (see GetComputedPointArrayNames).
 *
 * RequestData does what they all share: it empties the output, refuses an input without points
 * or with a NaN or infinite point with one error message, and then calls the subclass's
 * MapTextureCoordinates, which leaves the output empty on any error of its own.
 * An array it wrote whose values overflow their storage (texture coordinates beyond the float
 * range, the default) gets one error and an empty output too, also where the input had an array
 * of that name (the output's is the filter's own).
 *
 * Distributed runs (pvbatch with MPI, the request one piece of several): automatic parameters are
 * reduced over all ranks, so every piece gets the mapping of the whole dataset. An empty piece is
 * then no error (it takes part in the reductions and gives an empty output), and a NaN point on
 * any rank empties every piece, as it empties a serial run; the rank that has it reports it.
 */
#ifndef vtkTxkTextureMapFilter_h
#define vtkTxkTextureMapFilter_h

#include "vtkDataSetAlgorithm.h"
#include "vtkTxkFiltersTextureModule.h"

#include <string> // for GetComputedPointArrayNames
#include <vector> // for GetComputedPointArrayNames

class VTKTXKFILTERSTEXTURE_EXPORT vtkTxkTextureMapFilter : public vtkDataSetAlgorithm
{
public:
  vtkTypeMacro(vtkTxkTextureMapFilter, vtkDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Name of the output texture-coordinate array (default "TCoords").
  vtkSetStringMacro(TCoordsArrayName);
  vtkGetStringMacro(TCoordsArrayName);
  ///@}

  enum Precision
  {
    SINGLE_PRECISION = 0,
    DOUBLE_PRECISION = 1
  };

  ///@{
  /// Storage of the output arrays: SINGLE_PRECISION (float, default) or DOUBLE_PRECISION.
  vtkSetClampMacro(OutputPrecision, int, SINGLE_PRECISION, DOUBLE_PRECISION);
  vtkGetMacro(OutputPrecision, int);
  ///@}

protected:
  vtkTxkTextureMapFilter();
  ~vtkTxkTextureMapFilter() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// No input, or one that is not a vtkDataSet (a vtkTable, say), gets an empty polydata output
  /// here, so that the executive names the problem instead of a bare "returned failure".
  int RequestDataObject(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// Fills output (empty on entry) from input, whose points exist and are finite. Returns what
  /// RequestData returns: 1, also after reporting bad parameters with an empty output.
  virtual int MapTextureCoordinates(vtkDataSet* input, vtkDataSet* output) = 0;

  /// False, after one error message, when the input has no points or a non-finite point.
  bool ValidateInput(vtkDataSet* input);

  /// Names of the point arrays MapTextureCoordinates writes: the texture coordinates here, and a
  /// subclass's optional arrays. RequestData checks these, and only these, for overflow.
  virtual std::vector<std::string> GetComputedPointArrayNames() const;

  /// TCoordsArrayName, or "TCoords" when it was set to nothing.
  const char* GetTCoordsArrayNameOrDefault() const;

  char* TCoordsArrayName = nullptr;
  int OutputPrecision = SINGLE_PRECISION;

  /// The input's and output's pipeline information, set during MapTextureCoordinates (null
  /// otherwise): where the request's piece and the input's whole extent come from.
  vtkInformation* InputInformation = nullptr;
  vtkInformation* OutputInformation = nullptr;

private:
  vtkTxkTextureMapFilter(const vtkTxkTextureMapFilter&) = delete;
  void operator=(const vtkTxkTextureMapFilter&) = delete;
};

#endif
