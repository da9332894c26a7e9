// Where a mesh kernel's failure happened, as the text appended to its description.
// Private to the kernel.
#ifndef txk_FailureLocation_h
#define txk_FailureLocation_h

#include <sstream>
#include <string>

namespace txk
{

// " (cell C, point P)", " (cell C)", " (point P)" or "" for the indices that are >= 0.
inline std::string FailureLocation(long long cell, long long point)
{
  std::ostringstream text;
  if (cell >= 0)
  {
    text << " (cell " << cell;
    if (point >= 0)
    {
      text << ", point " << point;
    }
    text << ')';
  }
  else if (point >= 0)
  {
    text << " (point " << point << ')';
  }
  return text.str();
}

} // namespace txk

#endif
