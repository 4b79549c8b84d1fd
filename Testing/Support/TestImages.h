// Label images for the tests: synthetic ones built in memory and the mricron-data atlases.
#ifndef mmtest_TestImages_h
#define mmtest_TestImages_h

#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>

#include <string>
#include <vector>

namespace mmtest
{
struct Geometry
{
  double Spacing[3] = { 1, 1, 1 };
  double Origin[3] = { 0, 0, 0 };
  double Direction[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
};

/// An image of dims with `labels` (x fastest) as point scalars "labels" of ArrayType.
template <typename ArrayType>
vtkSmartPointer<vtkImageData> MakeImage(
  const int dims[3], const std::vector<long long>& labels, const Geometry& geometry = {})
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(dims[0], dims[1], dims[2]);
  image->SetSpacing(geometry.Spacing);
  image->SetOrigin(geometry.Origin);
  image->GetDirectionMatrix()->DeepCopy(geometry.Direction);
  auto values = vtkSmartPointer<ArrayType>::New();
  values->SetName("labels");
  values->SetNumberOfValues(static_cast<vtkIdType>(labels.size()));
  for (std::size_t i = 0; i < labels.size(); ++i)
  {
    values->SetValue(
      static_cast<vtkIdType>(i), static_cast<typename ArrayType::ValueType>(labels[i]));
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

/// Labels 0..count-1: Voronoi cells of random seeds, with a share `noise` of voxels
/// replaced by random labels so that every kind of cube configuration turns up.
std::vector<long long> RandomLabels(const int dims[3], int count, double noise, unsigned seed);

/// Spacing 0.8 x 1.3 x 2.1, an offset origin and a rotation about (1, 2, 3) by 0.7 rad,
/// optionally mirrored.
Geometry Rotated(bool mirrored);

/// The atlas `name` of Debian's mricron-data, or null when it is not installed.
vtkSmartPointer<vtkImageData> ReadAtlas(const std::string& name);

/// Where the atlases are looked for.
extern const std::string AtlasDirectory;
}

#endif
