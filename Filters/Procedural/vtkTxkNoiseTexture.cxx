#include "vtkTxkNoiseTexture.h"

#include "vtkTxkColorPoints.h"

vtkTxkNoiseTexture::vtkTxkNoiseTexture()
  : Colors(new vtkTxk::ColorPoints)
{
}

vtkTxkNoiseTexture::~vtkTxkNoiseTexture()
{
  delete this->Colors;
}

void vtkTxkNoiseTexture::AddColorPoint(double t, double r, double g, double b, double a)
{
  this->Colors->Points.push_back({ t, r, g, b, a });
  this->Modified();
}

void vtkTxkNoiseTexture::RemoveAllColorPoints()
{
  if (!this->Colors->Points.empty())
  {
    this->Colors->Points.clear();
    this->Modified();
  }
}

void vtkTxkNoiseTexture::ClearColorPointsQuietly()
{
  this->Colors->Points.clear();
}

int vtkTxkNoiseTexture::GetNumberOfColorPoints() const
{
  return static_cast<int>(this->Colors->Points.size());
}

void vtkTxkNoiseTexture::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Seed: " << this->Seed << "\n" << indent << "Octaves: " << this->Octaves << '\n';
  os << indent << "Lacunarity: " << this->Lacunarity << "\n" << indent << "Gain: " << this->Gain << '\n';
  os << indent << "Frequency: " << this->Frequency << "\n" << indent << "BandLimit: " << this->BandLimit << '\n';
  this->Colors->Print(os, "  ");
}
