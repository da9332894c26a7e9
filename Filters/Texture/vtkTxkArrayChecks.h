// Input checks shared by Texkit's filters.
#ifndef vtkTxkArrayChecks_h
#define vtkTxkArrayChecks_h

#include "vtkType.h"

#include <string>

class vtkDataArray;
class vtkDataSet;
class vtkImageData;
class vtkInformationVector;

namespace vtkTxk
{
/// Index of the lowest tuple with a NaN or infinite component, or -1 when every value is finite.
vtkIdType FindFirstNonFiniteTuple(vtkDataArray* array);

/// The largest magnitude among bounds (xmin, xmax, ..., zmax): how far from the origin the
/// coordinates reach, for messages about their precision there.
double LargestMagnitude(const double bounds[6]);

/// "" when every point array has one tuple per point and every cell array one per cell; else
/// names the first that does not ("Point array 'Height' has 9 tuples for 10 points: ...", without
/// a final period). The
/// filters copy tuples by point and cell id, so a short array would be read past its end.
std::string DescribeArrayLengthMismatch(vtkDataSet* input);

/// "" when every cell of a polydata or unstructured grid (and every polyhedron face) names
/// points in [0, number of points); else names the first cell that does not ("Cell 3 refers to
/// point 100000, but the input has 6 points", without a final period). Filters that read the
/// points of cells would read past the points' end. Other datasets have no explicit cells: "".
std::string DescribeCellPointOutOfRange(vtkDataSet* input);

/// DescribeArrayLengthMismatch, or when that is "", DescribeCellPointOutOfRange: the checks a
/// filter that reads cells' points and their arrays by index needs.
std::string DescribeIndexMismatch(vtkDataSet* input);

/// "" when every point of the image is finite (its index-to-physical matrix and its corners
/// are); else its origin and spacing, to quote in an error ("origin 0, 0, 0; spacing nan, 1, 1;
/// or the direction matrix"). Image points are implicit: a NaN spacing makes every one NaN
/// without a NaN in any array.
std::string DescribeNonFiniteImageGeometry(vtkImageData* image);

/// For a vtkDataSetAlgorithm's RequestDataObject: when input port 0 holds nothing or something
/// that is not a vtkDataSet (a vtkTable, say), gives output 0 an empty vtkPolyData and returns
/// true, so that the executive then names the problem ("Input port 0 ... has 0 connections but is
/// not optional", "... is of type vtkTable, but a vtkDataSet is required") instead of a bare
/// "returned failure for request". False otherwise: do the usual thing.
bool GiveWrongInputAnEmptyOutput(vtkInformationVector** inputVector, vtkInformationVector* outputVector);
}

#endif
