#include "GltfOutput.h"

#include "FileOutput.h"
#include "Messages.h"
#include "VtkMessages.h"

#include <nlohmann/json.hpp>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkGLTFWriter.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <array>
#include <initializer_list>
#include <string>
#include <utility>

namespace m3c::tool
{
namespace
{
using Json = nlohmann::ordered_json;

// A field array of one tuple, as vtkGLTFWriter reads its material (float arrays only).
void AddFloatField(vtkFieldData* fields, const char* name, std::initializer_list<float> values)
{
  vtkNew<vtkFloatArray> array;
  array->SetName(name);
  array->SetNumberOfComponents(static_cast<int>(values.size()));
  array->InsertNextTypedTuple(values.begin());
  fields->AddArray(array);
}

// vtkGLTFWriter's input: a block per material holding a block of its surface (the layout
// of the CityGML reader it was written for), the surface with the material's colour as
// field data diffuse_color and transparency.
vtkSmartPointer<vtkMultiBlockDataSet> WriterInput(const MaterialBlocks& materials)
{
  auto input = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  for (unsigned int b = 0; b < materials.Blocks->GetNumberOfBlocks(); ++b)
  {
    vtkNew<vtkPolyData> surface;
    surface->ShallowCopy(materials.Blocks->GetBlock(b));
    surface->SetFieldData(vtkNew<vtkFieldData>());
    if (const std::array<unsigned char, 4>* colour = materials.Colour(b))
    {
      const auto unit = [&](int c) { return (*colour)[c] / 255.0f; };
      AddFloatField(surface->GetFieldData(), "diffuse_color", { unit(0), unit(1), unit(2) });
      AddFloatField(surface->GetFieldData(), "transparency", { 1.0f - unit(3) });
    }
    vtkNew<vtkMultiBlockDataSet> part;
    part->SetBlock(0, surface);
    input->SetBlock(b, part);
  }
  return input;
}

// The writer names mesh i and node i "mesh<i>" and writes them in block order (nodes
// after the meshes' are its camera and its root). Checked rather than assumed: as many
// meshes as blocks, node i showing mesh i, and mesh i's positions as many as block i's
// points.
void NameMeshes(Json& gltf, const MaterialBlocks& materials)
{
  Json& meshes = gltf.at("meshes");
  Json& nodes = gltf.at("nodes");
  const std::size_t count = materials.Names.size();
  if (meshes.size() != count || nodes.size() < count)
  {
    Fail("vtkGLTFWriter wrote " + std::to_string(meshes.size()) + " meshes for " +
      std::to_string(count) + " materials");
  }
  for (std::size_t i = 0; i < count; ++i)
  {
    const std::size_t positions = meshes[i].at("primitives").at(0).at("attributes").at("POSITION");
    const vtkIdType points = materials.Blocks->GetBlock(static_cast<unsigned int>(i))
                               ->GetNumberOfElements(vtkDataObject::POINT);
    if (nodes[i].at("mesh") != i || gltf.at("accessors").at(positions).at("count") != points)
    {
      Fail("vtkGLTFWriter's mesh " + std::to_string(i) + " is not material " +
        Quoted(materials.Names[i]));
    }
    meshes[i]["name"] = materials.Names[i];
    nodes[i]["name"] = materials.Names[i];
  }
}

// vtkGLTFWriter's JSON for the materials, the meshes and nodes named.
std::string GltfOfMaterials(const MaterialBlocks& materials)
{
  vtkNew<vtkGLTFWriter> writer;
  writer->SetInputData(WriterInput(materials));
  writer->InlineDataOn();
  std::string text;
  const StepMessages messages =
    RunWatched({ writer }, false, [&] { text = writer->WriteToString(); });
  if (messages.Failed || text.empty())
  {
    Fail("vtkGLTFWriter failed" + (messages.Reason.empty() ? "" : ": " + messages.Reason));
  }
  try
  {
    Json gltf = Json::parse(std::exchange(text, std::string())); // the text freed once parsed
    NameMeshes(gltf, materials);
    return gltf.dump();
  }
  catch (const Json::exception& error)
  {
    Fail(std::string("vtkGLTFWriter's output is not the glTF expected: ") + error.what());
  }
}
}

std::size_t WriteGltf(
  const MaterialBlocks& materials, const Options& options, const std::string& path)
{
  SaveBytes(path, GltfOfMaterials(materials), "--gltf file " + Quoted(options.GltfPath));
  return materials.Names.size();
}
}
