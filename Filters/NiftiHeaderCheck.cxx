// The guard for VTK 9.1's NIfTI reader (ImageHeaderChecks.h).
#include "ImageHeaderChecks.h"

#include <vtk_zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <type_traits>

namespace m3c
{
// VTK 9.1's vtkNIFTIImageReader::RequestInformation looks the header's datatype up in a
// table with a loop that never tests for the table's end (its condition is
// "typeMap[2] != 0", always true): an unknown datatype makes it read on past the table
// until a word happens to match, giving a garbage scalar type, or until unmapped memory,
// dying with SIGBUS. RequestData then allocates the image the header announces before
// finding out whether the file holds it. So the header is checked first, through zlib as
// the reader does (gzopen reads .nii.gz and plain .nii alike): a NIfTI-2 signature is
// exact, else a NIfTI-1 magic or an Analyze 7.5 header; sizeof_hdr matches in the byte
// order the reader picks (by dim[0]); 1 to 7 dimensions of 1 to INT32_MAX points; one
// of the datatypes the reader maps, with its bitpix; a finite vox_offset >= 0; and a
// file (for .nii.gz: decompressed, which costs one more pass) that holds vox_offset plus
// the whole data array the dimensions announce. Returns the problem, or "" for a header
// the reader can take.
std::string NiftiHeaderProblem(const std::string& path)
{
  std::unique_ptr<std::remove_pointer_t<gzFile>, int (*)(gzFile)> file(
    gzopen(path.c_str(), "rb"), gzclose);
  if (!file)
  {
    return "cannot open the file";
  }
  constexpr int nifti1Size = 348;
  constexpr int nifti2Size = 540;
  unsigned char header[nifti2Size] = {};
  const int read = gzread(file.get(), header, nifti2Size);
  if (read < 0)
  {
    return "corrupt compressed data";
  }

  // The reader's version test: "n+N\0" or "niN\0" where NIfTI-1 has its data_type field.
  const unsigned char* signature = header + 4;
  const bool nifti2 = signature[0] == 'n' && (signature[1] == '+' || signature[1] == 'i') &&
    signature[2] >= '2' && signature[2] <= '9' && signature[3] == '\0';
  if (nifti2 && (signature[2] != '2' || std::memcmp(signature + 4, "\r\n\032\n", 4) != 0))
  {
    return "unsupported or damaged NIfTI-2 signature";
  }
  const unsigned char* magic = header + 344;
  const bool nifti1 =
    magic[0] == 'n' && (magic[1] == '+' || magic[1] == 'i') && magic[2] == '1' && magic[3] == '\0';
  if (read < (nifti2 ? nifti2Size : nifti1Size))
  {
    return "truncated NIfTI header";
  }

  bool swap = false;
  auto field = [&](std::size_t offset, auto value)
  {
    unsigned char bytes[sizeof(value)];
    std::memcpy(bytes, header + offset, sizeof(value));
    if (swap)
    {
      std::reverse(bytes, bytes + sizeof(value));
    }
    std::memcpy(&value, bytes, sizeof(value));
    return value;
  };
  // The layouts differ: dim[8] is int16 from byte 40 (NIfTI-1, Analyze) or int64 from 16.
  auto dimension = [&](int i)
  { return nifti2 ? field(16 + 8 * i, std::int64_t()) : field(40 + 2 * i, std::int16_t()); };
  swap = dimension(0) < 0 || dimension(0) > 7; // NIFTI_NEEDS_SWAP, as the reader decides
  if (field(0, std::int32_t()) != (nifti2 ? nifti2Size : nifti1Size))
  {
    return (nifti1 || nifti2) ? "NIfTI header with a wrong sizeof_hdr" : "not a NIfTI file";
  }

  const std::int64_t dimensions = dimension(0);
  if (dimensions < 1 || dimensions > 7)
  {
    return "NIfTI header with " + std::to_string(dimensions) + " dimensions (1 to 7 expected)";
  }
  double elements = 1;
  for (int i = 1; i <= dimensions; ++i)
  {
    const std::int64_t size = dimension(i);
    if (size < 1 || size > std::numeric_limits<std::int32_t>::max())
    {
      return "NIfTI dimension " + std::to_string(i) + " of size " + std::to_string(size);
    }
    elements *= static_cast<double>(size);
  }

  // The datatypes vtkNIFTIImageReader maps to VTK types, with their bits per voxel.
  static constexpr int datatypeBits[][2] = { { 2, 8 }, { 4, 16 }, { 8, 32 }, { 16, 32 }, { 32, 64 },
    { 64, 64 }, { 128, 24 }, { 256, 8 }, { 512, 16 }, { 768, 32 }, { 1024, 64 }, { 1280, 64 },
    { 1792, 128 }, { 2304, 32 } };
  const int datatype = field(nifti2 ? 12 : 70, std::int16_t());
  const int bitpix = field(nifti2 ? 14 : 72, std::int16_t());
  const auto type = std::find_if(std::begin(datatypeBits), std::end(datatypeBits),
    [&](const int(&entry)[2]) { return entry[0] == datatype; });
  if (type == std::end(datatypeBits))
  {
    return "unsupported NIfTI datatype " + std::to_string(datatype);
  }
  if (bitpix != (*type)[1])
  {
    return "NIfTI bitpix " + std::to_string(bitpix) + " does not match datatype " +
      std::to_string(datatype);
  }

  const double voxelOffset = nifti2 ? static_cast<double>(field(168, std::int64_t()))
                                    : static_cast<double>(field(108, float()));
  if (!std::isfinite(voxelOffset) || voxelOffset < 0)
  {
    return "NIfTI header with a bad vox_offset";
  }
  const double bytes = voxelOffset + elements * ((*type)[1] / 8);
  // Past 2^62 bytes no file holds the data, and z_off_t arithmetic could overflow.
  unsigned char last;
  if (bytes > std::ldexp(1.0, 62) ||
    gzseek(file.get(), static_cast<z_off_t>(bytes) - 1, SEEK_SET) < 0 ||
    gzread(file.get(), &last, 1) != 1)
  {
    return "NIfTI file shorter than the data its header announces";
  }
  return "";
}
}
