// A PLY file checked against its own header before VTK's reader sees it.
//
// VTK 9.2's vtkPLYReader aborts the process on a file cut short (an assertion for ASCII files,
// a double free for binary ones), on an ASCII line with fewer values than its element needs
// and on a property type it does not know. CheckPLYFile walks the header and the data the way
// that reader does (one line per element in ASCII, packed values in binary) without keeping
// them, so a bad file gets a message instead.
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
