#include "NrrdDeclaredShapeReader.h"

#include "ImageHeaderChecks.h"

#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkImageData.h"
#include "vtkNrrdReader.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtk_zlib.h"

#include <algorithm>
#include <fcntl.h>
#include <string>
#include <unistd.h>

namespace
{
class vtkNrrdDeclaredShapeReader : public vtkNrrdReader
{
public:
  static vtkNrrdDeclaredShapeReader* New();
  vtkTypeMacro(vtkNrrdDeclaredShapeReader, vtkNrrdReader);

protected:
  vtkNrrdDeclaredShapeReader() = default;

  // The reader's own header reading (its guess of the shape), then the declared shape.
  int ReadHeader() override { return this->Superclass::ReadHeader() && this->UseDeclaredShape(); }

  // VTK 9.1 inflates one value per voxel of a 3D image, whatever its number of components
  // (the rest of the output stays uninitialised): this inflates them all.
  int ReadDataGZip(vtkImageData* output) override;

private:
  bool UseDeclaredShape();
};

vtkStandardNewMacro(vtkNrrdDeclaredShapeReader);

bool vtkNrrdDeclaredShapeReader::UseDeclaredShape()
{
  const m3c::NrrdHeader header = m3c::ReadNrrdHeader(this->FileName);
  const std::size_t axes = header.Sizes.size();
  if (header.Dimension < 1 || static_cast<std::size_t>(header.Dimension) != axes)
  {
    return true; // the reader's reading stands (the header check passed it)
  }
  bool listAxis = false;
  if (header.Kinds.size() == axes)
  {
    listAxis = header.Kinds[0] != "domain" && header.Kinds[0] != "space";
  }
  else if (axes == 4)
  {
    listAxis = true;
  }
  else
  {
    return true; // no kinds: the reader's guess stands
  }
  const std::size_t first = listAxis ? 1 : 0;
  const std::size_t imageAxes = axes - first;
  if (imageAxes != 2 && imageAxes != 3)
  {
    vtkErrorMacro(<< "NRRD image with " << imageAxes << " axes besides "
                  << (listAxis ? "its list axis" : "no list axis") << " (2 or 3 are read)");
    return false;
  }
  for (const long size : header.Sizes)
  {
    if (size < 1)
    {
      vtkErrorMacro(<< "NRRD header with a size below 1");
      return false;
    }
  }
  this->NumberOfScalarComponents = listAxis ? static_cast<int>(header.Sizes[0]) : 1;
  this->FileDimensionality = static_cast<int>(imageAxes);
  for (std::size_t i = 0; i < 3; ++i)
  {
    this->DataExtent[2 * i] = 0;
    this->DataExtent[2 * i + 1] = i < imageAxes ? static_cast<int>(header.Sizes[first + i]) - 1 : 0;
    const bool spaced = header.Spacings.size() == axes && i < imageAxes;
    if (spaced && header.Spacings[first + i] > 0)
    {
      this->DataSpacing[i] = header.Spacings[first + i];
    }
  }
  return true;
}

int vtkNrrdDeclaredShapeReader::ReadDataGZip(vtkImageData* output)
{
  int outExtent[6];
  output->GetExtent(outExtent);
  if (!std::equal(outExtent, outExtent + 6, this->DataExtent))
  {
    vtkErrorMacro(<< "a gzip-encoded NRRD file is read whole, not in pieces");
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return 0;
  }
  vtkDataArray* scalars = output->GetPointData()->GetScalars();
  const int file = open(this->GetFileName(), O_RDONLY);
  const off_t start = static_cast<off_t>(this->GetHeaderSize());
  gzFile stream =
    file >= 0 && lseek(file, start, SEEK_SET) == start ? gzdopen(file, "rb") : nullptr;
  if (!stream)
  {
    if (file >= 0)
    {
      close(file);
    }
    vtkErrorMacro(<< "cannot open the data of " << this->GetFileName());
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
    return 0;
  }
  auto* bytes = static_cast<char*>(scalars->GetVoidPointer(0));
  const std::size_t total =
    static_cast<std::size_t>(scalars->GetDataSize()) * scalars->GetDataTypeSize();
  std::size_t done = 0;
  while (done < total)
  {
    const unsigned chunk = static_cast<unsigned>(std::min<std::size_t>(total - done, 1u << 30));
    const int read = gzread(stream, bytes + done, chunk);
    if (read <= 0)
    {
      break;
    }
    done += static_cast<std::size_t>(read);
  }
  gzclose(stream);
  if (done != total)
  {
    vtkErrorMacro(<< "the gzip data of " << this->GetFileName() << " ends after " << done << " of "
                  << total << " bytes");
    this->SetErrorCode(vtkErrorCode::PrematureEndOfFileError);
    return 0;
  }
  return 1;
}
}

namespace m3c
{
vtkSmartPointer<vtkImageReader2> NewNrrdDeclaredShapeReader()
{
  return vtkSmartPointer<vtkNrrdDeclaredShapeReader>::New();
}
}
