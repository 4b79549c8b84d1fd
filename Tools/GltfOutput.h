// m3c --gltf FILE.gltf: one glTF 2.0 file with one mesh and node per material, named and
// coloured from the label table (Documentation/Tool.md, "One file with every material").
#ifndef m3c_tool_GltfOutput_h
#define m3c_tool_GltfOutput_h

#include "CommandLine.h"
#include "SplitOutput.h"

#include <cstddef>
#include <string>

namespace m3c::tool
{
/// Writes the materials to `path` (a temporary file of options.GltfPath): vtkGLTFWriter's JSON with
/// the buffers inline (base64), each mesh and node then renamed to its material's name. Fails when
/// the writer's output does not match the materials mesh by mesh. Returns the number of meshes.
std::size_t WriteGltf(
  const MaterialBlocks& materials, const Options& options, const std::string& path);
}

#endif
