#include "VolumeMeshInputs.h"

#include "FileOutput.h"
#include "Messages.h"
#include "SurfaceArrays.h"

#include <vtkCellData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <exception>
#include <new>
#include <sstream>

namespace m3c::tool
{
m3c::PiecewiseLinearComplex WriteVolumeMeshInputs(
  const MeshResult& mesh, const Options& options, const std::vector<std::string>& paths)
{
  vtkPolyData* surface = mesh.Surface;
  const std::vector<double> xyz = Flatten<double>(surface->GetPoints()->GetData());
  const std::vector<long long> triangles = CellPointIds(surface, 3);
  const std::vector<long long> pairs =
    Flatten<long long>(surface->GetCellData()->GetArray("BoundaryLabels"));
  m3c::PiecewiseLinearComplex complex;
  try
  {
    complex = m3c::BuildPiecewiseLinearComplex(xyz.data(), xyz.size() / 3, triangles.data(),
      triangles.size() / 3, pairs.data(), options.Background);
  }
  catch (const std::bad_alloc&)
  {
    throw;
  }
  catch (const std::exception& error)
  {
    Fail("cannot export a volume mesh input: " + std::string(error.what()));
  }
  for (std::size_t i = 0; i < paths.size(); ++i)
  {
    const VolumeMeshExport& volumeExport = options.VolumeMeshExports[i];
    std::ostringstream text;
    switch (volumeExport.Format)
    {
      case VolumeMeshFormat::TetGen:
        m3c::WriteTetGenSmesh(complex, text);
        break;
      case VolumeMeshFormat::Medit:
        m3c::WriteMedit(complex, text);
        break;
      case VolumeMeshFormat::Gmsh:
        m3c::WriteGmsh(complex, text);
        break;
    }
    SaveBytes(paths[i], text.str(), Quoted(volumeExport.Path));
  }
  return complex;
}
}
