#include "StatsJson.h"

#include "FileOutput.h"
#include "LabelTableFiles.h"
#include "Messages.h"

#include <nlohmann/json.hpp>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkPolyData.h>

#ifndef M3C_VERSION
#define M3C_VERSION "unknown"
#endif

namespace m3c::tool
{
namespace
{
// The keys in the order written, so that the file reads top-down.
using Json = nlohmann::ordered_json;

template <typename T>
Json Triple(const T* values)
{
  return Json::array({ values[0], values[1], values[2] });
}

Json MaterialJson(const MaterialFigures& material, bool is2D, const char* cellName,
  double voxelVolume, const m3c::LabelTable& table)
{
  const m3c::MaterialMeasure& measure = material.Measure;
  Json json;
  json["label"] = measure.label;
  // null: no label table, or one without this label.
  const auto entry = table.find(measure.label);
  json["name"] = entry == table.end() ? Json() : Json(entry->second.Name);
  json["colour"] = entry == table.end() ? Json() : Json(entry->second.Colour);
  json[cellName] = measure.cells;
  // 2D: the boundary's length and the enclosed area; the volumes' names say so.
  json[is2D ? "length" : "area"] = measure.area;
  json[is2D ? "area" : "volume"] = measure.volume;
  json["voxels"] = material.Voxels;
  json[is2D ? "voxel_area" : "voxel_volume"] = static_cast<double>(material.Voxels) * voxelVolume;
  json["closed"] = material.UnmatchedEdges == 0;
  json["unmatched_edges"] = material.UnmatchedEdges;
  return json;
}
}

void WriteStats(const std::string& path, vtkImageData* image, const MeshResult& mesh,
  const Analysis& analysis, const Options& options, const Timings& timings)
{
  int dims[3];
  image->GetDimensions(dims);
  const bool is2D = mesh.CellSize == 2;
  const char* cellName = is2D ? "segments" : "triangles";

  Json json;
  json["tool"] = "m3c";
  json["version"] = M3C_VERSION;
  json["input"] = options.Input;
  json["layer"] = options.Layer < 0 ? Json() : Json(options.Layer);
  json["output"] = options.Output.empty() ? Json() : Json(options.Output);
  json["dimensions"] = Triple(dims);
  json["spacing"] = Triple(image->GetSpacing());
  json["origin"] = Triple(image->GetOrigin());
  json["image_dimension"] = is2D ? 2 : 3;
  json["background"] = options.Background;
  json["priority"] = options.Priority;
  json["selected_labels"] = options.Labels;
  json["label_table"] = options.LabelTableInInput ? Json(options.Input)
    : options.LabelTable.empty()                  ? Json()
                                                  : Json(options.LabelTable);
  json["points"] = mesh.Surface->GetNumberOfPoints();
  json[cellName] = mesh.Surface->GetNumberOfCells();
  json["material_count"] = analysis.Materials.size();
  json["closed_materials"] = analysis.ClosedCount;
  // false: "closed" states the filters' guarantee (see Analysis::ClosureChecked).
  json["closure_checked"] = analysis.ClosureChecked;
  json[is2D ? "voxel_area" : "voxel_volume"] = analysis.VoxelVolume;
  json["materials"] = Json::array();
  const m3c::LabelTable table = m3c::LabelTableArrays(mesh.Surface->GetFieldData());
  for (const MaterialFigures& material : analysis.Materials)
  {
    json["materials"].push_back(
      MaterialJson(material, is2D, cellName, analysis.VoxelVolume, table));
  }
  json["seconds"] = { { "read", timings.Read }, { "mesh", timings.Mesh },
    { "check", timings.Check }, { "write", timings.Write } };

  // Bytes of file names that are not UTF-8 become U+FFFD, so the file always parses.
  const std::string text = json.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
  SaveBytes(path, text, "stats " + Quoted(options.StatsPath));
}
}
