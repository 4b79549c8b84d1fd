#include "TestImages.h"

#include <vtkNIFTIImageReader.h>
#include <vtkNew.h>

#include <cmath>
#include <fstream>
#include <random>

namespace mmtest
{
const std::string AtlasDirectory = MULTIMATERIAL_ATLAS_DIR;

Geometry Rotated(bool mirrored)
{
  Geometry g;
  const double axis[3] = { 1 / std::sqrt(14.0), 2 / std::sqrt(14.0), 3 / std::sqrt(14.0) };
  const double c = std::cos(0.7), s = std::sin(0.7);
  for (int r = 0; r < 3; ++r)
  {
    for (int col = 0; col < 3; ++col)
    {
      double value = (1 - c) * axis[r] * axis[col] + (r == col ? c : 0.0);
      const int k = 3 - r - col;
      if (r != col)
      {
        const double sign = ((r + 1) % 3 == col) ? -1.0 : 1.0;
        value += sign * s * axis[k];
      }
      g.Direction[3 * r + col] = value * (mirrored && col == 0 ? -1.0 : 1.0);
    }
  }
  g.Spacing[0] = 0.8;
  g.Spacing[1] = 1.3;
  g.Spacing[2] = 2.1;
  g.Origin[0] = -4.5;
  g.Origin[1] = 3.25;
  g.Origin[2] = 10.0;
  return g;
}

std::vector<long long> RandomLabels(const int dims[3], int count, double noise, unsigned seed)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> anyLabel(0, count - 1);
  struct Seed
  {
    double X, Y, Z;
    int Label;
  };
  std::vector<Seed> seeds;
  for (int s = 0; s < 2 * count; ++s)
  {
    seeds.push_back(
      { unit(random) * dims[0], unit(random) * dims[1], unit(random) * dims[2], s % count });
  }
  std::vector<long long> labels(std::size_t(dims[0]) * dims[1] * dims[2]);
  std::size_t index = 0;
  for (int k = 0; k < dims[2]; ++k)
  {
    for (int j = 0; j < dims[1]; ++j)
    {
      for (int i = 0; i < dims[0]; ++i, ++index)
      {
        double best = 1e300;
        for (const Seed& s : seeds)
        {
          const double d = (i - s.X) * (i - s.X) + (j - s.Y) * (j - s.Y) + (k - s.Z) * (k - s.Z);
          if (d < best)
          {
            best = d;
            labels[index] = s.Label;
          }
        }
        if (unit(random) < noise)
        {
          labels[index] = anyLabel(random);
        }
      }
    }
  }
  return labels;
}

vtkSmartPointer<vtkImageData> ReadAtlas(const std::string& name)
{
  const std::string path = AtlasDirectory + "/" + name;
  if (!std::ifstream(path))
  {
    return nullptr;
  }
  vtkNew<vtkNIFTIImageReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->ShallowCopy(reader->GetOutput());
  return image;
}
}
