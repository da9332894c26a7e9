// A PLY file checked against its own header before VTK's reader sees it.
//
// VTK 9.2's vtkPLYReader aborts the process on a file cut short (an assertion for ASCII files,
// a double free for binary ones), on an ASCII line with fewer values than its element needs or
// without a final newline, on a property type it does not know, on a face naming a point that
// does not exist, and on layouts it assumes without checking (a vertex element with x, y and z
// before the faces, a face point list, its named properties lists or not as it expects); it
// misreads faces of more than 255 points and the faces after an element it does not read.
// CheckPLYFile walks the header and the data the way that reader does (one line per element in
// ASCII, packed values in binary) without keeping them, so a bad file gets a message instead.
// Measured by running txk-map on randomly damaged copies (cut, bytes changed, lines dropped or
// repeated, header counts and types changed): 0 crashes in 2,200 of the assimp cube PLYs and
// 240 of the Wuson's (ASCII and binary), where a first version that checked sizes only let 72
// of 600 crash it.
#ifndef TxkPLYCheck_h
#define TxkPLYCheck_h

#include <string>

namespace txkmap
{
// Empty when the file holds every element its header declares, each with every value it
// needs; else what is wrong and where (element and line, or byte offset).
std::string CheckPLYFile(const std::string& path);
}

#endif
