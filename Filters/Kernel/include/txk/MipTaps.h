// The downsampling weights one mip level applies along one axis, shared by the 2D MipPyramid and
// the 3D VolumePyramid (the 2D and 3D weights are products of these per-axis weights).
//
//  - even side n = 2m: parent i is the mean of children 2i and 2i+1;
//  - odd side n = 2m+1 (m >= 1): parent i (0 <= i < m) averages children 2i, 2i+1, 2i+2 with the
//    weights (m-i)/n, m/n, (i+1)/n. This 3-tap polyphase box gives every child the same total
//    weight m/n, so a level's mean is exactly its child level's mean;
//  - a side of 1 stays 1 (copied).
// The parent side is MipHalve(n) = floor(n/2), or 1 for n = 1.
#ifndef txk_MipTaps_h
#define txk_MipTaps_h

#include <vector>

namespace txk
{

inline int MipHalve(int side)
{
  return side > 1 ? side / 2 : 1;
}

// Up to 3 consecutive children First .. First+Count-1 with their weights (they sum to 1).
struct MipTaps
{
  int First = 0;
  int Count = 0;
  double Weight[3] = { 0, 0, 0 };
};

// The taps of parent i for a child side of childSide >= 1 (0 <= i < MipHalve(childSide)).
inline MipTaps MipParentTaps(int childSide, int i)
{
  if (childSide == 1)
  {
    return { 0, 1, { 1.0, 0, 0 } };
  }
  if (childSide % 2 == 0)
  {
    return { 2 * i, 2, { 0.5, 0.5, 0 } };
  }
  const double m = childSide / 2;
  const double n = childSide;
  return { 2 * i, 3, { (m - i) / n, m / n, (i + 1) / n } };
}

// The taps of every parent of a child side.
inline std::vector<MipTaps> MipAxisTaps(int childSide)
{
  std::vector<MipTaps> taps(MipHalve(childSide));
  for (int i = 0; i < static_cast<int>(taps.size()); ++i)
  {
    taps[i] = MipParentTaps(childSide, i);
  }
  return taps;
}

} // namespace txk

#endif
