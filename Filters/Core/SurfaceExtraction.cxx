#include "SurfaceExtraction.h"

#include "CubeCases.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <array>
#include <atomic>

namespace m3c
{
namespace
{
// ---- The cube-case library ---------------------------------------------------------
// A case is keyed by the ranks of its 8 corners, 3 bits each. Cases are computed on first
// use and kept for the life of the process in a two-level table of atomic pointers, so
// that threads share them without locks and warm runs compute none.
class CubeCaseLibrary
{
public:
  static constexpr int LowBits = 12;
  static constexpr std::uint32_t LowMask = (1u << LowBits) - 1;
  using Slot = std::atomic<const CubeCase*>;

  ~CubeCaseLibrary()
  {
    for (auto& block : this->Blocks)
    {
      Slot* slots = block.load();
      if (slots)
      {
        for (std::uint32_t i = 0; i <= LowMask; ++i)
        {
          delete slots[i].load();
        }
        delete[] slots;
      }
    }
  }

  const CubeCase* Get(std::uint32_t key, const std::uint8_t ranks[8])
  {
    Slot& slot = this->BlockOf(key >> LowBits)[key & LowMask];
    const CubeCase* known = slot.load(std::memory_order_acquire);
    if (known)
    {
      return known;
    }
    auto* computed = new CubeCase(ComputeCubeCase(ranks));
    if (slot.compare_exchange_strong(known, computed, std::memory_order_acq_rel))
    {
      return computed;
    }
    delete computed; // another thread stored the same case first
    return known;
  }

private:
  Slot* BlockOf(std::uint32_t high)
  {
    std::atomic<Slot*>& block = this->Blocks[high];
    Slot* slots = block.load(std::memory_order_acquire);
    if (!slots)
    {
      auto* fresh = new Slot[LowMask + 1];
      for (std::uint32_t i = 0; i <= LowMask; ++i)
      {
        fresh[i].store(nullptr, std::memory_order_relaxed);
      }
      if (block.compare_exchange_strong(slots, fresh, std::memory_order_acq_rel))
      {
        slots = fresh;
      }
      else
      {
        delete[] fresh;
      }
    }
    return slots;
  }

  std::array<std::atomic<Slot*>, 1u << (24 - LowBits)> Blocks{};
};

CubeCaseLibrary& Library()
{
  static CubeCaseLibrary library;
  return library;
}

// ---- Node ownership ---------------------------------------------------------------
// A node is written by the cube holding it at its lowest corner (its "own" mid-edges, face
// centres and centre); nodes on the far faces of the grid belong to the last cubes. The
// owner of node n of a cube is that cube shifted by Shift (bit a: +1 on axis a), where it is
// node Node.
struct Owner
{
  std::uint8_t Shift;
  std::uint8_t Node;
};

std::uint8_t NodeOffsetBits(int node)
{
  const auto p = CubeNodePosition(node);
  std::uint8_t bits = 0;
  for (int axis = 0; axis < 3; ++axis)
  {
    bits |= (p[axis] == 2 ? 1 : 0) << axis;
  }
  return bits;
}

int NodeAtPosition(const std::array<int, 3>& p)
{
  for (int n = 0; n < NumberOfCubeNodes; ++n)
  {
    if (CubeNodePosition(n) == p)
    {
      return n;
    }
  }
  return -1;
}

struct OwnershipTables
{
  // Indexed by the cube's "last" bits (bit a: the cube is the last one along axis a).
  std::array<std::uint32_t, 8> Ownable{};
  std::array<std::array<Owner, NumberOfCubeNodes>, 8> OwnerOf{};

  OwnershipTables()
  {
    for (int last = 0; last < 8; ++last)
    {
      for (int n = 0; n < NumberOfCubeNodes; ++n)
      {
        const std::uint8_t offset = NodeOffsetBits(n);
        const std::uint8_t shift = offset & ~last;
        if (shift == 0)
        {
          this->Ownable[last] |= 1u << n;
        }
        auto p = CubeNodePosition(n);
        for (int axis = 0; axis < 3; ++axis)
        {
          p[axis] -= ((shift >> axis) & 1) * 2;
        }
        this->OwnerOf[last][n] = { shift, static_cast<std::uint8_t>(NodeAtPosition(p)) };
      }
    }
  }
};

const OwnershipTables& Ownership()
{
  static const OwnershipTables tables;
  return tables;
}

// ---- Corner ranks -------------------------------------------------------------------
// Sorts the distinct materials of the corners (ascending = priority order) and returns the
// case key; ranks[c] is the position of corner c's material.
template <typename Material>
std::uint32_t RankCorners(const Material v[8], Material distinct[8], int& count, std::uint8_t ranks[8])
{
  count = 0;
  for (int c = 0; c < 8; ++c)
  {
    const Material x = v[c];
    int pos = 0;
    while (pos < count && distinct[pos] < x)
    {
      ++pos;
    }
    if (pos < count && distinct[pos] == x)
    {
      continue;
    }
    for (int q = count; q > pos; --q)
    {
      distinct[q] = distinct[q - 1];
    }
    distinct[pos] = x;
    ++count;
  }
  std::uint32_t key = 0;
  for (int c = 0; c < 8; ++c)
  {
    int r = 0;
    while (distinct[r] != v[c])
    {
      ++r;
    }
    ranks[c] = static_cast<std::uint8_t>(r);
    key |= static_cast<std::uint32_t>(r) << (3 * c);
  }
  return key;
}

constexpr int SlotBits = NumberOfCubeNodes; // low bits of a cube's packed word: owned nodes
constexpr std::uint64_t SlotMask = (1ull << SlotBits) - 1;

int PopCount(std::uint64_t x)
{
  return __builtin_popcountll(x);
}
}

// ---- The sweep ----------------------------------------------------------------------
template <typename Material>
struct VolumeSurface<Material>::Internals
{
  struct SurfaceCube
  {
    std::size_t Index; // linear cube index
    const CubeCase* Case;
  };
  // A block is one layer of cubes (fixed k) and a range of its rows.
  struct Block
  {
    int K, J0, J1;
    std::vector<SurfaceCube> Cubes;
    std::size_t Points = 0, Triangles = 0;
    std::size_t FirstPoint = 0, FirstTriangle = 0;
  };

  const Material* Values;
  std::array<int, 3> Dims;  // grid points
  std::array<int, 3> Cubes; // cubes per axis
  ExtractionSettings Settings;
  std::vector<Block> Blocks;
  std::vector<int> BlockOfRow; // row j -> block index within a layer
  int BlocksPerLayer = 1;
  // Per cube: points owned before it in its block (high bits) and its owned nodes.
  std::unique_ptr<std::uint64_t[]> Packed;
  std::size_t NumberOfPoints = 0, NumberOfTriangles = 0;

  void LoadCorners(std::size_t cube, Material v[8]) const
  {
    const std::size_t nx = this->Cubes[0], ny = this->Cubes[1];
    const std::size_t i = cube % nx, j = (cube / nx) % ny, k = cube / (nx * ny);
    const std::size_t sx = 1, sy = this->Dims[0], sz = sy * this->Dims[1];
    const Material* p = this->Values + i + j * sy + k * sz;
    v[0] = p[0];
    v[1] = p[sx];
    v[2] = p[sy];
    v[3] = p[sy + sx];
    v[4] = p[sz];
    v[5] = p[sz + sx];
    v[6] = p[sz + sy];
    v[7] = p[sz + sy + sx];
  }

  int LastBits(std::size_t cube) const
  {
    const std::size_t nx = this->Cubes[0], ny = this->Cubes[1];
    const std::size_t i = cube % nx, j = (cube / nx) % ny, k = cube / (nx * ny);
    return (i + 1 == nx ? 1 : 0) | (j + 1 == ny ? 2 : 0) | (k + 1 == std::size_t(this->Cubes[2]) ? 4 : 0);
  }

  void CountBlock(Block& block)
  {
    const std::size_t nx = this->Cubes[0], ny = this->Cubes[1];
    const std::size_t sy = this->Dims[0], sz = sy * this->Dims[1];
    const auto& ownable = Ownership().Ownable;
    CubeCaseLibrary& library = Library();
    Material v[8], distinct[8];
    std::uint8_t ranks[8];
    int count;
    for (int j = block.J0; j < block.J1; ++j)
    {
      const Material* row = this->Values + j * sy + block.K * sz;
      const int rowLast = (j + 1 == int(ny) ? 2 : 0) | (block.K + 1 == this->Cubes[2] ? 4 : 0);
      const std::size_t rowStart = (std::size_t(block.K) * ny + j) * nx;
      for (std::size_t i = 0; i < nx; ++i)
      {
        const Material* p = row + i;
        const Material a = p[0];
        if (a == p[1] && a == p[sy] && a == p[sy + 1] && a == p[sz] && a == p[sz + 1] &&
          a == p[sz + sy] && a == p[sz + sy + 1])
        {
          continue;
        }
        v[0] = p[0];
        v[1] = p[1];
        v[2] = p[sy];
        v[3] = p[sy + 1];
        v[4] = p[sz];
        v[5] = p[sz + 1];
        v[6] = p[sz + sy];
        v[7] = p[sz + sy + 1];
        const std::uint32_t key = RankCorners(v, distinct, count, ranks);
        const CubeCase* cubeCase = library.Get(key, ranks);
        const int last = rowLast | (i + 1 == nx ? 1 : 0);
        const std::uint64_t owned = cubeCase->NodeMask & ownable[last];
        const std::size_t index = rowStart + i;
        this->Packed[index] = (static_cast<std::uint64_t>(block.Points) << SlotBits) | owned;
        block.Points += PopCount(owned);
        block.Triangles += cubeCase->Triangles.size();
        block.Cubes.push_back({ index, cubeCase });
      }
    }
  }

  template <typename Real>
  void WriteBlock(const Block& block, Real* points, long long* triangles, Material* materials) const
  {
    const std::size_t nx = this->Cubes[0], ny = this->Cubes[1];
    const auto& ownership = Ownership();
    const auto& m = this->Settings.IndexToWorld;
    const std::uint32_t* order = this->Settings.OutputOrder.data();
    Material v[8], distinct[8];
    std::uint8_t ranks[8];
    int count;
    long long ids[NumberOfCubeNodes];
    std::size_t nextTriangle = block.FirstTriangle;
    for (const SurfaceCube& cube : block.Cubes)
    {
      this->LoadCorners(cube.Index, v);
      RankCorners(v, distinct, count, ranks);
      const int last = this->LastBits(cube.Index);
      const CubeCase& cubeCase = *cube.Case;
      for (std::uint32_t nodes = cubeCase.NodeMask; nodes; nodes &= nodes - 1)
      {
        const int n = __builtin_ctz(nodes);
        const Owner owner = ownership.OwnerOf[last][n];
        const std::size_t ownerIndex = cube.Index + (owner.Shift & 1) +
          ((owner.Shift >> 1) & 1) * nx + ((owner.Shift >> 2) & 1) * nx * ny;
        const std::uint64_t packed = this->Packed[ownerIndex];
        const std::size_t ownerJ = (ownerIndex / nx) % ny, ownerK = ownerIndex / (nx * ny);
        const Block& ownerBlock =
          this->Blocks[ownerK * this->BlocksPerLayer + this->BlockOfRow[ownerJ]];
        ids[n] = static_cast<long long>(ownerBlock.FirstPoint + (packed >> SlotBits) +
          PopCount(packed & SlotMask & ((1ull << owner.Node) - 1)));
      }
      // The nodes this cube owns.
      const std::size_t i = cube.Index % nx, j = (cube.Index / nx) % ny, k = cube.Index / (nx * ny);
      for (std::uint64_t owned = this->Packed[cube.Index] & SlotMask; owned; owned &= owned - 1)
      {
        const int n = __builtin_ctzll(owned);
        const auto local = CubeNodePosition(n);
        const double x = 2.0 * i + local[0], y = 2.0 * j + local[1], z = 2.0 * k + local[2];
        Real* out = points + 3 * ids[n];
        for (int r = 0; r < 3; ++r)
        {
          out[r] = static_cast<Real>(m[r][0] * x + m[r][1] * y + m[r][2] * z + m[r][3]);
        }
      }
      for (const CubeTriangle& t : cubeCase.Triangles)
      {
        const Material from = distinct[t.From], to = distinct[t.To];
        const bool swapped = order[from] > order[to];
        const bool flip = swapped != this->Settings.Mirrored;
        long long* out = triangles + 3 * nextTriangle;
        out[0] = ids[t.Node[0]];
        out[1] = ids[t.Node[flip ? 2 : 1]];
        out[2] = ids[t.Node[flip ? 1 : 2]];
        materials[2 * nextTriangle] = swapped ? to : from;
        materials[2 * nextTriangle + 1] = swapped ? from : to;
        ++nextTriangle;
      }
    }
  }

  // Runs work(block) over all blocks in a few sequential batches of parallel work, so that
  // progress and abort requests are handled on the calling thread.
  template <typename Work>
  bool ForEachBlock(double progressStart, double progressEnd, Work work)
  {
    constexpr std::size_t batches = 10;
    const std::size_t total = this->Blocks.size();
    for (std::size_t b = 0; b < batches; ++b)
    {
      if (this->Settings.AbortRequested && this->Settings.AbortRequested())
      {
        return false;
      }
      const std::size_t begin = total * b / batches, end = total * (b + 1) / batches;
      vtkSMPTools::For(begin, end, 1, [&](std::size_t first, std::size_t past) {
        for (std::size_t index = first; index < past; ++index)
        {
          work(this->Blocks[index]);
        }
      });
      if (this->Settings.Progress)
      {
        this->Settings.Progress(progressStart + (progressEnd - progressStart) * (b + 1) / batches);
      }
    }
    return true;
  }
};

template <typename Material>
VolumeSurface<Material>::VolumeSurface(
  const Material* values, const int dims[3], ExtractionSettings settings)
  : Impl(new Internals)
{
  Internals& d = *this->Impl;
  d.Values = values;
  d.Settings = std::move(settings);
  for (int a = 0; a < 3; ++a)
  {
    d.Dims[a] = dims[a];
    d.Cubes[a] = std::max(dims[a] - 1, 0);
  }
  // Enough blocks for load balance even when there are few layers.
  constexpr int wantedBlocks = 256;
  const int layers = d.Cubes[2], rows = d.Cubes[1];
  d.BlocksPerLayer = layers > 0 ? std::min(std::max(1, wantedBlocks / layers), std::max(rows, 1)) : 1;
  const int rowsPerBlock = (rows + d.BlocksPerLayer - 1) / std::max(d.BlocksPerLayer, 1);
  d.BlockOfRow.resize(rows);
  for (int j = 0; j < rows; ++j)
  {
    d.BlockOfRow[j] = j / std::max(rowsPerBlock, 1);
  }
  if (d.Cubes[0] > 0 && rows > 0)
  {
    for (int k = 0; k < layers; ++k)
    {
      for (int b = 0; b < d.BlocksPerLayer; ++b)
      {
        typename Internals::Block block;
        block.K = k;
        block.J0 = std::min(rows, b * rowsPerBlock);
        block.J1 = std::min(rows, (b + 1) * rowsPerBlock);
        d.Blocks.push_back(std::move(block));
      }
    }
  }
}

template <typename Material>
VolumeSurface<Material>::~VolumeSurface() = default;

template <typename Material>
bool VolumeSurface<Material>::Count()
{
  Internals& d = *this->Impl;
  const std::size_t cubes = std::size_t(d.Cubes[0]) * d.Cubes[1] * d.Cubes[2];
  // Left uninitialised: only surface cubes are ever written or read.
  d.Packed.reset(new std::uint64_t[std::max<std::size_t>(cubes, 1)]);
  if (!d.ForEachBlock(0.0, 0.5, [&](typename Internals::Block& block) { d.CountBlock(block); }))
  {
    return false;
  }
  for (auto& block : d.Blocks)
  {
    block.FirstPoint = d.NumberOfPoints;
    block.FirstTriangle = d.NumberOfTriangles;
    d.NumberOfPoints += block.Points;
    d.NumberOfTriangles += block.Triangles;
  }
  return true;
}

template <typename Material>
std::size_t VolumeSurface<Material>::GetNumberOfPoints() const
{
  return this->Impl->NumberOfPoints;
}

template <typename Material>
std::size_t VolumeSurface<Material>::GetNumberOfTriangles() const
{
  return this->Impl->NumberOfTriangles;
}

template <typename Material>
template <typename Real>
bool VolumeSurface<Material>::Write(Real* points, long long* triangles, Material* boundaryMaterials)
{
  Internals& d = *this->Impl;
  return d.ForEachBlock(0.5, 1.0, [&](const typename Internals::Block& block) {
    d.WriteBlock(block, points, triangles, boundaryMaterials);
  });
}

// ---- Planes -------------------------------------------------------------------------
template <typename Material>
PlaneContours<Material> ExtractPlaneContours(
  const Material* values, const int dims[2], const ExtractionSettings& settings)
{
  PlaneContours<Material> result;
  const int nu = dims[0], nv = dims[1];
  if (nu < 2 || nv < 2)
  {
    return result;
  }
  // Node ids per grid point: its +u edge, its +v edge, and the centre of its square.
  std::vector<long long> nodeIds(std::size_t(nu) * nv * 3, -1);
  const auto& m = settings.IndexToWorld;
  auto nodeId = [&](int i, int j, int node) {
    // Square node -> (grid point, slot): edges 0 (+u at j), 1 (+v at i+1), 2 (+u at j+1),
    // 3 (+v at i), centre.
    static constexpr int du[5] = { 0, 1, 0, 0, 0 }, dv[5] = { 0, 0, 1, 0, 0 };
    static constexpr int slot[5] = { 0, 1, 0, 1, 2 };
    const std::size_t key = (std::size_t(j + dv[node]) * nu + (i + du[node])) * 3 + slot[node];
    long long& id = nodeIds[key];
    if (id < 0)
    {
      id = static_cast<long long>(result.Points.size() / 3);
      const auto local = SquareNodePosition(node);
      const double x = 2.0 * i + local[0], y = 2.0 * j + local[1];
      for (int r = 0; r < 3; ++r)
      {
        result.Points.push_back(m[r][0] * x + m[r][1] * y + m[r][3]);
      }
    }
    return id;
  };
  const std::uint32_t* order = settings.OutputOrder.data();
  for (int j = 0; j + 1 < nv; ++j)
  {
    if (settings.Progress && j % 64 == 0)
    {
      settings.Progress(double(j) / (nv - 1));
    }
    for (int i = 0; i + 1 < nu; ++i)
    {
      const Material* p = values + std::size_t(j) * nu + i;
      const Material corners[4] = { p[0], p[1], p[nu + 1], p[nu] };
      if (corners[0] == corners[1] && corners[0] == corners[2] && corners[0] == corners[3])
      {
        continue;
      }
      Material distinct[8];
      Material padded[8] = { corners[0], corners[1], corners[2], corners[3], corners[0],
        corners[0], corners[0], corners[0] };
      std::uint8_t ranks8[8];
      int count;
      RankCorners(padded, distinct, count, ranks8);
      const SquareCase square = ComputeSquareCase(ranks8);
      for (int s = 0; s < square.NumberOfSegments; ++s)
      {
        const SquareSegment& seg = square.Segments[s];
        // Travelling From -> To the Left material lies on the left, where (b - a) x n
        // points away: Left is component 0 unless the output order says otherwise.
        const Material left = distinct[seg.Left], right = distinct[seg.Right];
        const bool swapped = order[left] > order[right];
        const bool flip = swapped != settings.Mirrored;
        const long long a = nodeId(i, j, seg.From), b = nodeId(i, j, seg.To);
        result.Segments.push_back(flip ? b : a);
        result.Segments.push_back(flip ? a : b);
        result.BoundaryMaterials.push_back(swapped ? right : left);
        result.BoundaryMaterials.push_back(swapped ? left : right);
      }
    }
  }
  return result;
}

#define M3C_INSTANTIATE(Material)                                                          \
  template class VolumeSurface<Material>;                                                  \
  template bool VolumeSurface<Material>::Write<float>(float*, long long*, Material*);      \
  template bool VolumeSurface<Material>::Write<double>(double*, long long*, Material*);    \
  template PlaneContours<Material> ExtractPlaneContours<Material>(                         \
    const Material*, const int[2], const ExtractionSettings&);
M3C_INSTANTIATE(std::uint8_t)
M3C_INSTANTIATE(std::uint16_t)
M3C_INSTANTIATE(std::uint32_t)
#undef M3C_INSTANTIATE
}
