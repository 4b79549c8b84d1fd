#include "SurfaceWriters.h"

#include "FileOutput.h"
#include "Messages.h"
#include "PlainFormats.h"
#include "VtkMessages.h"

#include <vtkErrorCode.h>
#include <vtkPolyData.h>
#include <vtkPolyDataWriter.h>
#include <vtkSTLWriter.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataWriter.h>

#include <cstring>
#include <functional>

namespace m3c::tool
{
namespace
{
// Chosen by measurement on a 9.4 M triangle surface (Documentation/Benchmarks.md): LZ4
// at level 9 (LZ4's own default acceleration, which here is both faster and smaller than
// level 1) in blocks of 1 MiB writes 10-13x as fast as zlib at VTK's default level 5 in
// 32 KiB blocks, and reads 2.6x as fast, in a file 2.4x the size; VTK 9.1 and ParaView 5.11
// read it. Writing the connectivity as 32-bit integers would take a conversion pass that
// costs more than it saves.
constexpr int CompressionLevel = 9;
constexpr std::size_t CompressionBlockBytes = 1 << 20;

vtkSmartPointer<vtkXMLPolyDataWriter> XmlWriter()
{
  auto writer = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  writer->SetCompressorTypeToLZ4();
  writer->SetCompressionLevel(CompressionLevel);
  writer->SetBlockSize(CompressionBlockBytes);
  writer->SetHeaderTypeToUInt64();
  return writer;
}

// The reason a VTK writer failed, from its error code and messages.
std::string WriterFailure(unsigned long errorCode, const StepMessages& messages,
  const std::string& temporaryPath, const std::string& target)
{
  if (errorCode > 0 && errorCode < vtkErrorCode::FirstVTKErrorCode)
  {
    // The XML writer stores errno and may still return 1.
    return std::strerror(static_cast<int>(errorCode));
  }
  if (errorCode == vtkErrorCode::OutOfDiskSpaceError)
  {
    // Legacy and STL writers use this code for any failed write; their own text names
    // our temporary file and says it deletes it.
    return "write failed (out of disk space?)";
  }
  std::string reason = !messages.Reason.empty() ? messages.Reason : messages.Printed;
  if (reason.empty())
  {
    return errorCode == vtkErrorCode::CannotOpenFileError ? "cannot open the file"
                                                          : "the writer failed";
  }
  for (std::size_t at = reason.find(temporaryPath); at != std::string::npos;
       at = reason.find(temporaryPath, at + target.size()))
  {
    reason.replace(at, temporaryPath.size(), target);
  }
  return reason;
}
}

void WriteSurface(vtkPolyData* surface, int cellSize, const SurfaceFile& file)
{
  const std::string& path = file.Path;
  const std::string what = Quoted(file.Target);
  // vtkXMLWriter is no vtkWriter; both have Write(), so keep the algorithm and a call.
  vtkSmartPointer<vtkAlgorithm> writer;
  std::function<int()> write;
  switch (file.Format)
  {
    case OutputFormat::XMLPolyData:
    {
      auto xml = XmlWriter();
      xml->SetFileName(path.c_str());
      writer = xml;
      write = [xml]() { return xml->Write(); };
      break;
    }
    case OutputFormat::LegacyVTK:
    {
      auto legacy = vtkSmartPointer<vtkPolyDataWriter>::New();
      legacy->SetFileTypeToBinary();
      // 4.2 is still read by every VTK-based tool; 5.1 only by VTK >= 9.
      legacy->SetFileVersion(vtkPolyDataWriter::VTK_LEGACY_READER_VERSION_4_2);
      legacy->SetFileName(path.c_str());
      writer = legacy;
      write = [legacy]() { return legacy->Write(); };
      break;
    }
    case OutputFormat::STL:
    {
      auto stl = vtkSmartPointer<vtkSTLWriter>::New();
      stl->SetFileTypeToBinary();
      stl->SetFileName(path.c_str());
      writer = stl;
      write = [stl]() { return stl->Write(); };
      break;
    }
    case OutputFormat::PLY:
      SaveBytes(path, PlyBytes(surface, file.Colour), what);
      return;
    case OutputFormat::OBJ:
      SaveBytes(path, ObjText(surface, cellSize), what);
      return;
  }
  writer->SetInputDataObject(0, surface);
  int written = 0;
  const StepMessages messages = RunWatched({ writer }, true, [&] { written = write(); });
  const unsigned long errorCode = writer->GetErrorCode();
  if (written != 1 || errorCode != 0 || !messages.Reason.empty())
  {
    Fail("cannot write " + what + ": " + WriterFailure(errorCode, messages, path, file.Target));
  }
}
}
