#include "TestImages.h"

#include <vtkNIFTIImageReader.h>
#include <vtkNew.h>

#include <fstream>
#include <random>

namespace mmtest
{
const std::string AtlasDirectory = MULTIMATERIAL_ATLAS_DIR;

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
