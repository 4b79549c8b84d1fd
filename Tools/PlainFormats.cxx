#include "PlainFormats.h"

#include "Messages.h"
#include "SurfaceArrays.h"

#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <vector>

#ifndef M3C_VERSION
#define M3C_VERSION "unknown"
#endif

namespace m3c::tool
{
namespace
{
// Appends value as little-endian bytes, whatever the host order.
template <typename T>
void AppendLittleEndian(std::string& bytes, T value)
{
  unsigned char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  const std::uint16_t probe = 1;
  if (*reinterpret_cast<const unsigned char*>(&probe) != 1)
  {
    std::reverse(raw, raw + sizeof(T));
  }
  bytes.append(reinterpret_cast<const char*>(raw), sizeof(T));
}
}

std::string ObjText(vtkPolyData* surface, int cellSize)
{
  vtkPoints* points = surface->GetPoints();
  // Enough digits to give back each coordinate exactly.
  const char* format =
    points->GetDataType() == VTK_DOUBLE ? "v %.17g %.17g %.17g\n" : "v %.9g %.9g %.9g\n";
  const std::vector<double> xyz = Flatten<double>(points->GetData());
  const std::vector<long long> cellPoints = CellPointIds(surface, cellSize);
  std::string text = "# m3c " M3C_VERSION " multi-material surface\n";
  text.reserve(xyz.size() * 12 + cellPoints.size() * 8);
  char line[160];
  for (std::size_t i = 0; i + 2 < xyz.size(); i += 3)
  {
    const int length = std::snprintf(line, sizeof(line), format, xyz[i], xyz[i + 1], xyz[i + 2]);
    text.append(line, static_cast<std::size_t>(length));
  }
  const char keyword = cellSize == 3 ? 'f' : 'l';
  for (std::size_t i = 0; i < cellPoints.size(); i += cellSize)
  {
    text += keyword;
    for (int k = 0; k < cellSize; ++k)
    {
      text += ' ';
      text += std::to_string(cellPoints[i + k] + 1); // OBJ counts from 1
    }
    text += '\n';
  }
  return text;
}

std::string PlyBytes(vtkPolyData* surface, const std::array<unsigned char, 4>* colour)
{
  vtkPoints* points = surface->GetPoints();
  const bool doublePoints = points->GetDataType() == VTK_DOUBLE;
  const std::vector<double> xyz = Flatten<double>(points->GetData());
  const std::vector<long long> cellPoints = CellPointIds(surface, 3);
  const std::size_t numCells = cellPoints.size() / 3;
  if (xyz.size() / 3 > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
  {
    Fail("too many points for a PLY file; use .vtp");
  }
  const char* coordinateType = doublePoints ? "double" : "float";
  std::string bytes = std::string("ply\nformat binary_little_endian 1.0\n") +
    "comment m3c " M3C_VERSION " multi-material surface\n" + "element vertex " +
    std::to_string(xyz.size() / 3) + "\n" + "property " + coordinateType + " x\nproperty " +
    coordinateType + " y\nproperty " + coordinateType + " z\n" +
    (colour ? "property uchar red\nproperty uchar green\nproperty uchar blue\n"
              "property uchar alpha\n"
            : "") +
    "element face " + std::to_string(numCells) + "\n" +
    "property list uchar int vertex_indices\nend_header\n";
  bytes.reserve(bytes.size() + xyz.size() * (doublePoints ? 8 : 4) + numCells * 13 +
    (colour ? xyz.size() / 3 * 4 : 0));
  for (std::size_t i = 0; i < xyz.size(); ++i)
  {
    if (doublePoints)
    {
      AppendLittleEndian(bytes, xyz[i]);
    }
    else
    {
      AppendLittleEndian(bytes, static_cast<float>(xyz[i]));
    }
    if (colour && i % 3 == 2)
    {
      bytes.append(reinterpret_cast<const char*>(colour->data()), colour->size());
    }
  }
  for (std::size_t i = 0; i < cellPoints.size(); i += 3)
  {
    bytes += static_cast<char>(3);
    for (int k = 0; k < 3; ++k)
    {
      AppendLittleEndian(bytes, static_cast<std::int32_t>(cellPoints[i + k]));
    }
  }
  return bytes;
}
}
