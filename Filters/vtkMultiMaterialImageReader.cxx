#include "vtkMultiMaterialImageReader.h"

#include "ImageHeaderChecks.h"
#include "LabelGrid.h"
#include "LabelTableFiles.h"
#include "NrrdDeclaredShapeReader.h"
#include "SlicerSegmentation.h"
#include "VtkMessageText.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkErrorCode.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMetaImageReader.h"
#include "vtkNIFTIImageReader.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkXMLImageDataReader.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <sys/stat.h>
#include <vector>

vtkStandardNewMacro(vtkMultiMaterialImageReader);

namespace
{
struct Format
{
  const char* Extension;
  const char* Name;
};

// Longest extension first where one ends another (.nii.gz before a plain .gz would).
const Format Formats[] = { { ".nii", "NIfTI" }, { ".nii.gz", "NIfTI" }, { ".mha", "MetaImage" },
  { ".mhd", "MetaImage" }, { ".nrrd", "NRRD" }, { ".vti", "VTK XML image" } };

bool EndsWith(const std::string& text, const char* suffix)
{
  const std::size_t length = std::strlen(suffix);
  return text.size() > length && text.compare(text.size() - length, length, suffix) == 0;
}

std::string Quoted(const char* text)
{
  return std::string("'") + text + "'";
}

// The labels of the image's first component (its layer), in increasing order; false for
// values that are not integers.
template <typename Value>
bool PresentLabels(const Value* values, vtkImageData* image, std::vector<long long>& labels)
{
  const int* dims = image->GetDimensions();
  const long long step = image->GetPointData()->GetScalars()->GetNumberOfComponents();
  const m3c::LabelBlock<Value> block{ values, { dims[0], dims[1], dims[2] },
    { step, step * dims[0], step * dims[0] * dims[1] } };
  std::string error;
  return m3c::CollectLabels(block, labels, error);
}
}

vtkMultiMaterialImageReader::vtkMultiMaterialImageReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkMultiMaterialImageReader::~vtkMultiMaterialImageReader()
{
  this->SetFileName(nullptr);
}

const char* vtkMultiMaterialImageReader::GetFormatName(const char* fileName)
{
  if (!fileName)
  {
    return nullptr;
  }
  std::string name = fileName;
  name = name.substr(name.find_last_of('/') + 1);
  std::transform(name.begin(), name.end(), name.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const Format& format : Formats)
  {
    if (EndsWith(name, format.Extension))
    {
      return format.Name;
    }
  }
  return nullptr;
}

const char* vtkMultiMaterialImageReader::GetExtensionList()
{
  return ".nii, .nii.gz, .mha, .mhd, .nrrd or .vti";
}

std::string vtkMultiMaterialImageReader::FileProblem() const
{
  const char* format = GetFormatName(this->FileName);
  if (!format)
  {
    return "unknown extension of " + Quoted(this->FileName) + "; expected " + GetExtensionList();
  }
  std::FILE* probe = std::fopen(this->FileName, "rb");
  if (!probe)
  {
    return "cannot open " + Quoted(this->FileName) + ": " + std::strerror(errno);
  }
  std::fclose(probe);
  struct stat info;
  if (stat(this->FileName, &info) == 0 && S_ISDIR(info.st_mode))
  {
    return "cannot read " + Quoted(this->FileName) + ": it is a directory";
  }
  const std::string name = format;
  const std::string header = name == "NIfTI" ? m3c::NiftiHeaderProblem(this->FileName)
    : name == "MetaImage"                    ? m3c::MetaImageHeaderProblem(this->FileName)
    : name == "NRRD"                         ? m3c::NrrdHeaderProblem(this->FileName)
                                             : std::string();
  return header.empty() ? header : "cannot read " + Quoted(this->FileName) + ": " + header;
}

void vtkMultiMaterialImageReader::PrepareReader(const char* format)
{
  if (!this->Reader || this->ReaderFormat != format)
  {
    const std::string name = format;
    if (name == "NIfTI")
    {
      this->Reader = vtkSmartPointer<vtkNIFTIImageReader>::New();
    }
    else if (name == "MetaImage")
    {
      this->Reader = vtkSmartPointer<vtkMetaImageReader>::New();
    }
    else if (name == "NRRD")
    {
      this->Reader = m3c::NewNrrdDeclaredShapeReader();
    }
    else
    {
      this->Reader = vtkSmartPointer<vtkXMLImageDataReader>::New();
    }
    this->ReaderFormat = name;
    vtkNew<vtkCallbackCommand> relay;
    relay->SetCallback(&vtkMultiMaterialImageReader::OnReaderMessage);
    relay->SetClientData(this);
    this->Reader->AddObserver(vtkCommand::ErrorEvent, relay);
    this->Reader->AddObserver(vtkCommand::WarningEvent, relay);
  }
  // Both reader families have SetFileName(const char*), in different classes.
  if (auto* xml = vtkXMLImageDataReader::SafeDownCast(this->Reader))
  {
    xml->SetFileName(this->FileName);
  }
  else
  {
    vtkImageReader2::SafeDownCast(this->Reader)->SetFileName(this->FileName);
  }
}

void vtkMultiMaterialImageReader::OnReaderMessage(
  vtkObject*, unsigned long event, void* self, void* message)
{
  auto* reader = static_cast<vtkMultiMaterialImageReader*>(self);
  const std::string text = m3c::PlainMessage(message ? static_cast<const char*>(message) : "");
  if (event == vtkCommand::WarningEvent)
  {
    vtkWarningWithObjectMacro(reader, << text);
  }
  else if (reader->ReaderError.empty())
  {
    reader->ReaderError = text.empty() ? "the " + reader->ReaderFormat + " reader failed" : text;
  }
}

bool vtkMultiMaterialImageReader::ReaderSucceeded()
{
  if (this->ReaderError.empty() && this->Reader->GetErrorCode() == vtkErrorCode::NoError)
  {
    return true;
  }
  const std::string reason =
    this->ReaderError.empty() ? "not a valid " + this->ReaderFormat + " file" : this->ReaderError;
  const unsigned long code = this->Reader->GetErrorCode();
  this->Refuse(code != vtkErrorCode::NoError ? code : vtkErrorCode::FileFormatError,
    "cannot read " + Quoted(this->FileName) + ": " + reason);
  return false;
}

void vtkMultiMaterialImageReader::Refuse(unsigned long errorCode, const std::string& problem)
{
  this->SetErrorCode(errorCode);
  vtkErrorMacro(<< problem);
  // Not the image of an earlier file.
  if (vtkImageData* output = vtkImageData::GetData(this->GetOutputInformation(0)))
  {
    output->Initialize();
  }
}

int vtkMultiMaterialImageReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  this->SetErrorCode(vtkErrorCode::NoError);
  this->ReaderError.clear();
  this->Refused = true; // until the information is complete
  if (!this->FileName || !*this->FileName)
  {
    this->Refuse(vtkErrorCode::NoFileNameError, "no FileName given");
    return 0;
  }
  const std::string problem = this->FileProblem();
  if (!problem.empty())
  {
    const bool unopened = problem.rfind("cannot open", 0) == 0;
    this->Refuse(
      unopened ? vtkErrorCode::CannotOpenFileError : vtkErrorCode::FileFormatError, problem);
    return 0;
  }
  this->PrepareReader(GetFormatName(this->FileName));
  this->Reader->UpdateInformation();
  if (!this->ReaderSucceeded())
  {
    return 0;
  }

  vtkInformation* inner = this->Reader->GetOutputInformation(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkInformationIntegerVectorKey* extent = vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT();
  if (!inner->Has(extent))
  {
    this->Refuse(vtkErrorCode::FileFormatError,
      "cannot read " + Quoted(this->FileName) + ": not a valid " + this->ReaderFormat + " file");
    return 0;
  }
  outInfo->CopyEntry(inner, extent);
  for (vtkInformationDoubleVectorKey* key :
    { vtkDataObject::SPACING(), vtkDataObject::ORIGIN(), vtkDataObject::DIRECTION() })
  {
    if (inner->Has(key))
    {
      outInfo->CopyEntry(inner, key);
    }
  }
  // The scalar type and components the header announces.
  vtkInformation* scalars = vtkDataObject::GetActiveFieldInformation(
    inner, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
  const int components = scalars && scalars->Has(vtkDataObject::FIELD_NUMBER_OF_COMPONENTS())
    ? scalars->Get(vtkDataObject::FIELD_NUMBER_OF_COMPONENTS())
    : 1;
  if (!this->PrepareLayer(components))
  {
    return 0;
  }
  if (inner->Has(vtkDataObject::POINT_DATA_VECTOR()))
  {
    outInfo->CopyEntry(inner, vtkDataObject::POINT_DATA_VECTOR(), 1);
  }
  if (this->ReadLayer >= 0 && scalars)
  {
    vtkDataObject::SetPointDataActiveScalarInfo(
      outInfo, scalars->Get(vtkDataObject::FIELD_ARRAY_TYPE()), 1);
  }
  this->Refused = false;
  return 1;
}

bool vtkMultiMaterialImageReader::PrepareLayer(int components)
{
  this->Segments.reset();
  this->ReadLayer = -1;
  const std::string file = Quoted(this->FileName);
  if (this->ReaderFormat == "NRRD")
  {
    const m3c::NrrdHeader header = m3c::ReadNrrdHeader(this->FileName);
    if (m3c::HasSlicerSegments(header.KeyValues))
    {
      this->Segments = std::make_unique<m3c::SlicerSegmentation>(
        m3c::ParseSlicerSegmentation(header.KeyValues, components));
      for (const std::string& warning : this->Segments->Warnings)
      {
        this->WarnOnce("The segmentation " + file + ": " + warning + ".");
      }
    }
  }
  if (this->Layer >= components)
  {
    this->Refuse(vtkErrorCode::FileFormatError,
      "cannot read layer " + std::to_string(this->Layer) + " of " + file + ": it has " +
        std::to_string(components) + (components == 1 ? " layer" : " layers") +
        " (components per voxel)");
    return false;
  }
  if (this->Layer < 0 && components > 1 && this->Segments)
  {
    this->Refuse(vtkErrorCode::FileFormatError,
      "cannot mesh " + file + " as one surface: it is a segmentation of " +
        std::to_string(components) + " layers, whose segments may overlap (" +
        m3c::DescribeLayers(*this->Segments) +
        "); mesh one layer at a time (the reader's Layer property, m3c --layer K)");
    return false;
  }
  this->ReadLayer = components > 1 ? this->Layer : -1;
  return true;
}

void vtkMultiMaterialImageReader::KeepLayer(vtkImageData* output) const
{
  vtkDataArray* all = output->GetPointData()->GetScalars();
  if (!all || this->ReadLayer < 0 || this->ReadLayer >= all->GetNumberOfComponents())
  {
    return;
  }
  vtkSmartPointer<vtkDataArray> layer = vtkSmartPointer<vtkDataArray>::Take(all->NewInstance());
  layer->SetName(all->GetName());
  layer->SetNumberOfComponents(1);
  layer->SetNumberOfTuples(all->GetNumberOfTuples());
  layer->CopyComponent(0, all, this->ReadLayer);
  output->GetPointData()->SetScalars(layer);
}

void vtkMultiMaterialImageReader::AddSegments(vtkImageData* output, bool wholeImage)
{
  if (!this->Segments)
  {
    return;
  }
  const int layer = std::max(this->ReadLayer, 0);
  const auto found = this->Segments->Layers.find(layer);
  const m3c::LabelTable table =
    found == this->Segments->Layers.end() ? m3c::LabelTable() : found->second;
  m3c::AddLabelTableArrays(table, output->GetFieldData());
  vtkDataArray* scalars = output->GetPointData()->GetScalars();
  if (!wholeImage || !scalars || table.empty())
  {
    return;
  }
  std::vector<long long> present;
  bool collected = false;
  switch (scalars->GetDataType())
  {
    vtkTemplateMacro(collected = PresentLabels(
                       static_cast<const VTK_TT*>(scalars->GetVoidPointer(0)), output, present));
  }
  std::string missing;
  for (const auto& labelEntry : table)
  {
    if (collected && !std::binary_search(present.begin(), present.end(), labelEntry.first))
    {
      missing += (missing.empty() ? "" : ", ") + Quoted(labelEntry.second.Name.c_str()) + " (" +
        std::to_string(labelEntry.first) + ")";
    }
  }
  if (!missing.empty())
  {
    this->WarnOnce("The segmentation " + Quoted(this->FileName) + " has segments that no voxel" +
      (this->ReadLayer >= 0 ? " of layer " + std::to_string(layer) : std::string()) +
      " holds: " + missing + ".");
  }
}

void vtkMultiMaterialImageReader::WarnOnce(const std::string& warning)
{
  if (this->WarnedFile != this->FileName)
  {
    this->WarnedFile = this->FileName;
    this->Warned.clear();
  }
  if (this->Warned.insert(warning).second)
  {
    vtkWarningMacro(<< warning);
  }
}

int vtkMultiMaterialImageReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outInfo);
  // Some executives (ParaView's) ask for data after the information failed: the refusal
  // was reported then.
  if (this->Refused)
  {
    output->Initialize();
    return 0;
  }
  int extent[6];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent);
  this->ReaderError.clear();
  this->Reader->UpdateExtent(extent);
  if (!this->ReaderSucceeded())
  {
    return 0;
  }
  output->ShallowCopy(this->Reader->GetOutputDataObject(0));
  this->KeepLayer(output);
  int wholeExtent[6];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), wholeExtent);
  this->AddSegments(output, std::equal(extent, extent + 6, wholeExtent));
  return 1;
}

void vtkMultiMaterialImageReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "Layer: " << this->Layer << "\n";
  os << indent << "Format: " << (this->Reader ? this->ReaderFormat : std::string("(none)")) << "\n";
}
