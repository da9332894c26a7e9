// A check of a NIfTI file against what VTK's vtkNIFTIImageReader assumes, made before that reader
// reads it. VTK 9.2's reader ends the process on a header with an unknown data type (a segfault)
// and reads a file cut short without a word, the missing voxels left as they were.
#ifndef TxkNIfTICheck_h
#define TxkNIfTICheck_h

#include <string>

namespace txkcarve
{
/// "" when the NIfTI-1 or NIfTI-2 file at path (.nii, .nii.gz, or a .hdr or .img of a pair; a
/// gzip stream is read through) has a header of known size and byte order, 1 to 7 dimensions of
/// at least one voxel each, a data type vtkNIFTIImageReader reads with the matching bits per
/// voxel, and at least the voxels the header announces after its data offset; else one sentence
/// saying what is wrong.
std::string CheckNIfTIFile(const std::string& path);
}

#endif
