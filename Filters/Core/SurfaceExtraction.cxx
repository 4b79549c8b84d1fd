#include "SurfaceExtraction.h"

#include "CubeCases.h"
#include "NodeClassification.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstring>
#include <memory>
#include <mutex>
#include <new>

namespace m3c
{
namespace
{
// Asks for the cache line at an address that will be read soon; nothing where the
// compiler offers no such hint.
inline void Prefetch(const void* address)
{
#if defined(__GNUC__)
  __builtin_prefetch(address);
#else
  (void)address;
#endif
}

// ---- The cube-case library ---------------------------------------------------------
// A cube case as the sweep reads it: its header, then its triangles, in one block, so
// that a cube touches one or two cache lines of it. Junction-dense images use tens of
// thousands of cases, too many for the caches when each is two scattered allocations.
struct PackedCase
{
  std::uint32_t NodeMask;
  std::uint16_t NumberOfTriangles;
  std::array<std::uint8_t, NumberOfCubeNodes - FirstFaceNode> Holders;

  const CubeTriangle* begin() const
  {
    return reinterpret_cast<const CubeTriangle*>(
      reinterpret_cast<const unsigned char*>(this) + sizeof(PackedCase));
  }
  const CubeTriangle* end() const { return this->begin() + this->NumberOfTriangles; }
};
static_assert(alignof(CubeTriangle) == 1, "triangles follow the header unaligned");

// A case is keyed by the ranks of its 8 corners, 3 bits each. Cases are computed on first
// use and kept for the life of the process in a two-level table of atomic pointers, so
// that threads share them without locks and warm runs compute none. They are packed
// one after another in large chunks, in the order they were first needed.
class CubeCaseLibrary
{
public:
  static constexpr int LowBits = 12;
  static constexpr std::uint32_t LowMask = (1u << LowBits) - 1;
  using Slot = std::atomic<const PackedCase*>;

  ~CubeCaseLibrary()
  {
    for (auto& block : this->Blocks)
    {
      delete[] block.load();
    }
  }

  /// Starts fetching the slot of a case that Get will be asked for soon.
  void PrefetchSlot(std::uint32_t key) { Prefetch(&this->BlockOf(key >> LowBits)[key & LowMask]); }

  const PackedCase* Get(std::uint32_t key)
  {
    Slot& slot = this->BlockOf(key >> LowBits)[key & LowMask];
    const PackedCase* known = slot.load(std::memory_order_acquire);
    if (known)
    {
      return known;
    }
    std::uint8_t ranks[8];
    for (int c = 0; c < 8; ++c)
    {
      ranks[c] = (key >> (3 * c)) & 7;
    }
    const PackedCase* computed = this->Pack(ComputeCubeCase(ranks));
    // Another thread may have stored the same case first; the copy packed here stays
    // unused.
    return slot.compare_exchange_strong(known, computed, std::memory_order_acq_rel) ? computed
                                                                                    : known;
  }

private:
  static constexpr std::size_t ChunkBytes = std::size_t(1) << 20;

  const PackedCase* Pack(const CubeCase& cubeCase)
  {
    const std::size_t triangleBytes = cubeCase.Triangles.size() * sizeof(CubeTriangle);
    // Headers stay aligned: each packed case takes a multiple of the header's alignment.
    const std::size_t bytes = (sizeof(PackedCase) + triangleBytes + alignof(PackedCase) - 1) /
      alignof(PackedCase) * alignof(PackedCase);
    unsigned char* storage;
    {
      std::lock_guard<std::mutex> lock(this->PackingMutex);
      if (this->Chunks.empty() || this->ChunkUsed + bytes > ChunkBytes)
      {
        this->Chunks.emplace_back(new unsigned char[ChunkBytes]);
        this->ChunkUsed = 0;
      }
      storage = this->Chunks.back().get() + this->ChunkUsed;
      this->ChunkUsed += bytes;
    }
    auto* packed = new (storage) PackedCase{ cubeCase.NodeMask,
      static_cast<std::uint16_t>(cubeCase.Triangles.size()), cubeCase.Holders };
    std::uninitialized_copy(cubeCase.Triangles.begin(), cubeCase.Triangles.end(),
      reinterpret_cast<CubeTriangle*>(storage + sizeof(PackedCase)));
    return packed;
  }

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
  std::mutex PackingMutex;
  std::vector<std::unique_ptr<unsigned char[]>> Chunks;
  std::size_t ChunkUsed = 0;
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
  std::array<std::array<double, 3>, NumberOfCubeNodes> Position{}; // doubled, in the cube

  OwnershipTables()
  {
    for (int n = 0; n < NumberOfCubeNodes; ++n)
    {
      const auto p = CubeNodePosition(n);
      this->Position[n] = { double(p[0]), double(p[1]), double(p[2]) };
    }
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
// Built at compile time: a function-local table would test its guard on every call.
struct BitTables
{
  std::array<std::uint32_t, 256> SpreadRanks{}; // bit c of a mask -> rank 1 at corner c
  std::array<std::uint8_t, 1024> PopCount{};
  constexpr BitTables()
  {
    for (int mask = 0; mask < 256; ++mask)
    {
      for (int c = 0; c < 8; ++c)
      {
        this->SpreadRanks[mask] |= static_cast<std::uint32_t>((mask >> c) & 1) << (3 * c);
      }
    }
    for (int x = 1; x < 1024; ++x)
    {
      this->PopCount[x] = static_cast<std::uint8_t>(this->PopCount[x >> 1] + (x & 1));
    }
  }
};

constexpr BitTables Bits{};

// Sorts the distinct materials of the corners (ascending = priority order) into distinct
// and returns the case key: 3 bits per corner, the rank of its material.
template <typename Material>
std::uint32_t RankCorners(const Material v[8], Material distinct[8])
{
  Material lo = v[0], hi = v[0];
  for (int c = 1; c < 8; ++c)
  {
    lo = std::min(lo, v[c]);
    hi = std::max(hi, v[c]);
  }
  int highMask = 0;
  bool twoMaterials = true;
  for (int c = 0; c < 8; ++c)
  {
    highMask |= (v[c] == hi) << c;
    twoMaterials &= (v[c] == hi) | (v[c] == lo);
  }
  distinct[0] = lo;
  distinct[1] = hi;
  if (twoMaterials) // by far the most common surface cube
  {
    return Bits.SpreadRanks[highMask];
  }
  // A corner's rank is the number of distinct materials below its own, counted at the
  // corners where each material first occurs. Without branches: junction cubes come in
  // every pattern, and mispredicted branches cost more than the comparisons.
  std::uint32_t firsts = 0;
  for (int c = 0; c < 8; ++c)
  {
    bool repeated = false;
    for (int p = 0; p < c; ++p)
    {
      repeated |= v[p] == v[c];
    }
    firsts |= static_cast<std::uint32_t>(!repeated) << c;
  }
  std::uint32_t key = 0;
  for (int c = 0; c < 8; ++c)
  {
    std::uint32_t rank = 0;
    for (int q = 0; q < 8; ++q)
    {
      rank += ((firsts >> q) & 1) & static_cast<std::uint32_t>(v[q] < v[c]);
    }
    key |= rank << (3 * c);
    distinct[rank] = v[c];
  }
  return key;
}

int PopCount(std::uint32_t slots)
{
  const auto& table = Bits.PopCount;
  return table[slots & 1023] + table[(slots >> 10) & 1023];
}
}

// ---- The sweep ----------------------------------------------------------------------
template <typename Material>
struct VolumeSurface<Material>::Internals
{
  struct SurfaceCube
  {
    std::uint32_t I;
    std::uint32_t FirstPoint; // points owned by the cubes before it in its block
    std::uint32_t Owned;      // the nodes it owns (bit n: node n)
    // The holder counts of its faces of side 0, read by the cubes below them with the
    // fields above, so that classing a face centre reads no other cube's case.
    std::array<std::uint8_t, 3> LowFaceHolders;
    const PackedCase* Case;
    std::array<Material, 8> Distinct; // its materials in rank order
  };
  // A block is one layer of cubes (fixed k) and a range of its rows; its surface cubes
  // are kept in grid order, RowStart[r] being the first of row J0 + r.
  struct Block
  {
    int K, J0, J1;
    std::vector<SurfaceCube> Cubes;
    std::vector<std::uint32_t> RowStart;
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
  std::size_t NumberOfPoints = 0, NumberOfTriangles = 0, NumberOfSurfaceCubes = 0;

  const Block& BlockOf(std::size_t j, std::size_t k) const
  {
    return this->Blocks[k * this->BlocksPerLayer + this->BlockOfRow[j]];
  }

  void CountBlock(Block& block)
  {
    const std::size_t nx = this->Cubes[0], ny = this->Cubes[1];
    const std::size_t sy = this->Dims[0], sz = sy * this->Dims[1];
    const auto& ownable = Ownership().Ownable;
    block.RowStart.reserve(block.J1 - block.J0 + 1);
    // Surface cubes are typically a few percent of a block; reserving for one in eight
    // saves most regrowth without touching memory that stays unused.
    block.Cubes.reserve(std::size_t(block.J1 - block.J0) * nx / 8);
    CubeCaseLibrary& library = Library();
    // A cube is on the surface where any corner differs from corner 0; the row-wide test
    // vectorises, and runs of homogeneous cubes are skipped a machine word at a time.
    std::vector<Material> differs(nx + sizeof(std::uint64_t));
    constexpr std::size_t perWord = sizeof(std::uint64_t) / sizeof(Material);
    std::vector<std::uint32_t> keys;
    keys.reserve(nx);
    Material v[8];
    for (int j = block.J0; j < block.J1; ++j)
    {
      const std::size_t rowStart = block.Cubes.size();
      block.RowStart.push_back(static_cast<std::uint32_t>(rowStart));
      const Material* a = this->Values + j * sy + block.K * sz;
      const Material* b = a + sy;
      const Material* c = a + sz;
      const Material* d = c + sy;
      for (std::size_t i = 0; i < nx; ++i)
      {
        const Material x = a[i];
        differs[i] = static_cast<Material>((x ^ a[i + 1]) | (x ^ b[i]) | (x ^ b[i + 1]) |
          (x ^ c[i]) | (x ^ c[i + 1]) | (x ^ d[i]) | (x ^ d[i + 1]));
      }
      std::fill(differs.begin() + nx, differs.end(), Material(0));
      // A row in three steps, so that what the library reads for a cube is fetched
      // while the row's other cubes are worked on: their keys, then their cases, then
      // what the cases say. Junction-dense images use tens of thousands of cases, more
      // than the caches hold, and the two reads of each would otherwise wait in turn.
      keys.clear();
      for (std::size_t i = 0; i < nx; ++i)
      {
        if (i % perWord == 0)
        {
          std::uint64_t word;
          std::memcpy(&word, &differs[i], sizeof(word));
          if (word == 0)
          {
            i += perWord - 1;
            continue;
          }
        }
        if (!differs[i])
        {
          continue;
        }
        v[0] = a[i];
        v[1] = a[i + 1];
        v[2] = b[i];
        v[3] = b[i + 1];
        v[4] = c[i];
        v[5] = c[i + 1];
        v[6] = d[i];
        v[7] = d[i + 1];
        SurfaceCube cube;
        cube.I = static_cast<std::uint32_t>(i);
        keys.push_back(RankCorners(v, cube.Distinct.data()));
        library.PrefetchSlot(keys.back());
        block.Cubes.push_back(cube);
      }
      SurfaceCube* row = block.Cubes.data() + rowStart;
      for (std::size_t n = 0; n < keys.size(); ++n)
      {
        row[n].Case = library.Get(keys[n]);
        Prefetch(row[n].Case);
      }
      const int rowLast = (j + 1 == int(ny) ? 2 : 0) | (block.K + 1 == this->Cubes[2] ? 4 : 0);
      for (std::size_t n = 0; n < keys.size(); ++n)
      {
        SurfaceCube& cube = row[n];
        cube.Owned = cube.Case->NodeMask & ownable[rowLast | (cube.I + 1 == nx ? 1 : 0)];
        for (int axis = 0; axis < 3; ++axis)
        {
          cube.LowFaceHolders[axis] = cube.Case->Holders[2 * axis];
        }
        cube.FirstPoint = static_cast<std::uint32_t>(block.Points);
        block.Points += PopCount(cube.Owned);
        block.Triangles += cube.Case->NumberOfTriangles;
      }
    }
    block.RowStart.push_back(static_cast<std::uint32_t>(block.Cubes.size()));
  }

  // The surface cubes of one row by x; only the positions of its cubes are set.
  struct RowIndex
  {
    const SurfaceCube* Cubes = nullptr;
    std::size_t FirstPoint = 0; // of the row's block
    std::vector<std::uint32_t> At;
  };

  void IndexRow(std::size_t j, std::size_t k, RowIndex& row) const
  {
    if (j >= std::size_t(this->Cubes[1]) || k >= std::size_t(this->Cubes[2]))
    {
      return; // rows beyond the grid own nothing
    }
    const Block& block = this->BlockOf(j, k);
    const SurfaceCube* begin = block.Cubes.data() + block.RowStart[j - block.J0];
    const SurfaceCube* end = block.Cubes.data() + block.RowStart[j - block.J0 + 1];
    row.Cubes = begin;
    row.FirstPoint = block.FirstPoint;
    for (const SurfaceCube* cube = begin; cube != end; ++cube)
    {
      row.At[cube->I] = static_cast<std::uint32_t>(cube - begin);
    }
  }

  template <typename Real>
  void WriteBlock(const Block& block, Real* points, long long* triangles, Material* materials,
    std::uint8_t* nodeTypes) const
  {
    const std::size_t nx = this->Cubes[0], ny = this->Cubes[1], nz = this->Cubes[2];
    const auto& ownership = Ownership();
    const auto& m = this->Settings.IndexToWorld;
    const double* offset = this->Settings.IndexOffset;
    const std::uint32_t* order = this->Settings.OutputOrder.data();
    long long ids[NumberOfCubeNodes];
    std::size_t nextTriangle = block.FirstTriangle;
    const std::size_t k = block.K;
    // A node's owner is this cube or a neighbour at +1 in x, y or z: in the rows
    // (j, k), (j + 1, k), (j, k + 1), (j + 1, k + 1), which are indexed by x. Moving to
    // the next row, two of them are the last row's.
    std::array<RowIndex, 4> owners;
    for (RowIndex& row : owners)
    {
      row.At.resize(nx);
    }
    for (int j = block.J0; j < block.J1; ++j)
    {
      if (j == block.J0)
      {
        for (int r = 0; r < 4; ++r)
        {
          this->IndexRow(j + (r & 1), k + (r >> 1), owners[r]);
        }
      }
      else
      {
        std::swap(owners[0], owners[1]);
        std::swap(owners[2], owners[3]);
        this->IndexRow(j + 1, k, owners[1]);
        this->IndexRow(j + 1, k + 1, owners[3]);
      }
      const SurfaceCube* rowEnd = block.Cubes.data() + block.RowStart[j - block.J0 + 1];
      for (const SurfaceCube* cube = block.Cubes.data() + block.RowStart[j - block.J0];
           cube != rowEnd; ++cube)
      {
        const std::size_t i = cube->I;
        const int last = (i + 1 == nx ? 1 : 0) | (j + 1 == int(ny) ? 2 : 0) | (k + 1 == nz ? 4 : 0);
        auto holderOf = [&](Owner owner)
        {
          const RowIndex& row = owners[owner.Shift >> 1];
          return row.Cubes + row.At[i + (owner.Shift & 1)];
        };
        // The cases of the next cubes are fetched while this one is written.
        constexpr int ahead = 4;
        if (rowEnd - cube > ahead)
        {
          Prefetch(cube[ahead].Case);
          Prefetch(reinterpret_cast<const unsigned char*>(cube[ahead].Case) + 64);
        }
        const PackedCase& cubeCase = *cube->Case;
        for (std::uint32_t nodes = cubeCase.NodeMask; nodes; nodes &= nodes - 1)
        {
          const int n = __builtin_ctz(nodes);
          const Owner owner = ownership.OwnerOf[last][n];
          const SurfaceCube* holder = holderOf(owner);
          ids[n] = static_cast<long long>(owners[owner.Shift >> 1].FirstPoint + holder->FirstPoint +
            PopCount(holder->Owned & ((1u << owner.Node) - 1)));
        }
        // The nodes this cube owns.
        for (std::uint32_t owned = cube->Owned; owned; owned &= owned - 1)
        {
          const int n = __builtin_ctz(owned);
          const auto& local = ownership.Position[n];
          const double x = 2.0 * i + local[0] + offset[0];
          const double y = 2.0 * j + local[1] + offset[1];
          const double z = 2.0 * k + local[2] + offset[2];
          Real* out = points + 3 * ids[n];
          for (int r = 0; r < 3; ++r)
          {
            out[r] = static_cast<Real>(m[r][0] * x + m[r][1] * y + m[r][2] * z + m[r][3]);
          }
          if (n < FirstFaceNode)
          {
            nodeTypes[ids[n]] = SimpleNode;
          }
        }
        // A face centre is classed by the cube on the low side of its face, which adds
        // the counts of both cubes (the cube on the high side holds it as the face of
        // side 0), or by the cube on the high side where the grid has none below.
        const std::size_t position[3] = { i, std::size_t(j), k };
        for (std::uint32_t centres = cubeCase.NodeMask >> FirstFaceNode; centres;
             centres &= centres - 1)
        {
          const int c = __builtin_ctz(centres), n = FirstFaceNode + c;
          int holders = cubeCase.Holders[c];
          if (n != CubeCentreNode)
          {
            const int axis = c / 2;
            if (c % 2 == 0 && position[axis] > 0)
            {
              continue;
            }
            const Owner owner = ownership.OwnerOf[last][n];
            if (c % 2 == 1 && owner.Shift != 0)
            {
              holders += holderOf(owner)->LowFaceHolders[axis];
            }
          }
          nodeTypes[ids[n]] = holders == NoJunction ? SimpleNode
            : holders == 2                          ? EdgeNode
                                                    : CornerNode;
        }
        for (const CubeTriangle& t : cubeCase)
        {
          const Material from = cube->Distinct[t.From], to = cube->Distinct[t.To];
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
      vtkSMPTools::For(begin, end, 1,
        [&](std::size_t first, std::size_t past)
        {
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
  d.BlocksPerLayer =
    layers > 0 ? std::min(std::max(1, wantedBlocks / layers), std::max(rows, 1)) : 1;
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
    d.NumberOfSurfaceCubes += block.Cubes.size();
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
std::size_t VolumeSurface<Material>::GetNumberOfSurfaceCubes() const
{
  return this->Impl->NumberOfSurfaceCubes;
}

template <typename Material>
template <typename Real>
bool VolumeSurface<Material>::Write(
  Real* points, long long* triangles, Material* boundaryMaterials, std::uint8_t* nodeTypes)
{
  Internals& d = *this->Impl;
  return d.ForEachBlock(0.5, 1.0,
    [&](typename Internals::Block& block)
    { d.WriteBlock(block, points, triangles, boundaryMaterials, nodeTypes); });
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
  auto nodeId = [&](int i, int j, int node)
  {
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
      const double x = 2.0 * i + local[0] + settings.IndexOffset[0];
      const double y = 2.0 * j + local[1] + settings.IndexOffset[1];
      for (int r = 0; r < 3; ++r)
      {
        result.Points.push_back(
          m[r][0] * x + m[r][1] * y + m[r][2] * settings.IndexOffset[2] + m[r][3]);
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
      const Material padded[8] = { corners[0], corners[1], corners[2], corners[3], corners[0],
        corners[0], corners[0], corners[0] };
      const std::uint32_t key = RankCorners(padded, distinct);
      std::uint8_t ranks[4];
      for (int c = 0; c < 4; ++c)
      {
        ranks[c] = (key >> (3 * c)) & 7;
      }
      const SquareCase square = ComputeSquareCase(ranks);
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

#define M3C_INSTANTIATE(Material)                                                                  \
  template class VolumeSurface<Material>;                                                          \
  template bool VolumeSurface<Material>::Write<float>(                                             \
    float*, long long*, Material*, std::uint8_t*);                                                 \
  template bool VolumeSurface<Material>::Write<double>(                                            \
    double*, long long*, Material*, std::uint8_t*);                                                \
  template PlaneContours<Material> ExtractPlaneContours<Material>(                                 \
    const Material*, const int[2], const ExtractionSettings&);
M3C_INSTANTIATE(std::uint8_t)
M3C_INSTANTIATE(std::uint16_t)
M3C_INSTANTIATE(std::uint32_t)
#undef M3C_INSTANTIATE
}
