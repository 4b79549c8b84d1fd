// The mesh the decimation (Decimation.h) changes: points, triangles with their material
// keys, the triangles around each point and the materials of each, and which points and
// triangles are still alive. Read by the costs, the rules and the guards; changed only by
// the decimator's steps. Plain C++.
#ifndef m3c_DecimationMesh_h
#define m3c_DecimationMesh_h

#include "LargeArrays.h"
#include "Vector3.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

namespace m3c
{
struct CompressedLists;

namespace decimation
{
using Id = std::int32_t;
constexpr double Infinity = std::numeric_limits<double>::infinity();

using V3 = Vector3;

// The triangles around a point, in the order they were added. A point has few (about
// six, rarely more than twelve), so they are kept in the list's own cache line and go to
// the heap only beyond that: the checks read the lists of a dozen points per step.
class alignas(64) TriangleList
{
public:
  static constexpr std::uint32_t InlineCapacity = 12;

  const Id* begin() const { return this->Data(); }
  const Id* end() const { return this->Data() + this->Count; }
  Id* begin() { return this->Data(); }
  Id* end() { return this->Data() + this->Count; }
  std::size_t size() const { return this->Count; }
  bool empty() const { return this->Count == 0; }
  Id front() const { return this->Data()[0]; }

  void push_back(Id t)
  {
    if (this->Count == this->Capacity)
    {
      std::unique_ptr<Id[]> larger(new Id[2 * this->Capacity]);
      std::copy(this->begin(), this->end(), larger.get());
      this->Heap = std::move(larger);
      this->Capacity *= 2;
    }
    this->Data()[this->Count++] = t;
  }

  // Removes the entry at `at`; the others keep their order.
  void erase(Id* at)
  {
    std::copy(at + 1, this->end(), at);
    --this->Count;
  }

  // Empties the list and gives back its heap memory.
  void clear()
  {
    this->Count = 0;
    this->Capacity = InlineCapacity;
    this->Heap.reset();
  }

private:
  const Id* Data() const
  {
    return this->Capacity > InlineCapacity ? this->Heap.get() : this->Local;
  }
  Id* Data() { return this->Capacity > InlineCapacity ? this->Heap.get() : this->Local; }

  std::uint32_t Count = 0;
  std::uint32_t Capacity = InlineCapacity;
  std::unique_ptr<Id[]> Heap;
  Id Local[InlineCapacity];
};

// The sorted materials around p, fixed for the run: a node moves only onto a neighbour
// holding all of its materials, and every material keeps a fan around each of its
// nodes, so no node gains or loses one.
struct MaterialSet
{
  const Id* First;
  const Id* Last;
  std::size_t Size() const { return static_cast<std::size_t>(this->Last - this->First); }
  bool Includes(MaterialSet o) const
  {
    return std::includes(this->First, this->Last, o.First, o.Last);
  }
};

// Built in three steps, in this order: the constructor reads and checks the input,
// ClassifyCorners marks the points that never move, and ListTrianglesAround lists the
// triangles around each point, which every query below but Contains and PairOf reads.
struct DecimationMesh
{
  // Throws std::invalid_argument for more than 2^31 - 1 points or triangles, lockedPoints
  // neither empty nor one per point, a non-finite point or a point id out of range.
  DecimationMesh(const double* points, std::size_t numberOfPoints, const long long* triangles,
    std::size_t numberOfTriangles, const long long* materials,
    const std::vector<bool>& lockedPoints);

  // Corner nodes, and the locked points with them. `around`: the triangles around each
  // input point (CompressedLists.h).
  void ClassifyCorners(const long long* triangles, const long long* materials,
    const CompressedLists& around, const std::vector<bool>& lockedPoints);

  // Triangles around each point (in increasing triangle order), the points' materials, and
  // every point in a triangle and every triangle alive.
  void ListTrianglesAround();

  Id PairOf(Id t) const { return this->Keys[t][2]; }

  bool Contains(Id t, Id p) const
  {
    return this->Tri[t][0] == p || this->Tri[t][1] == p || this->Tri[t][2] == p;
  }

  MaterialSet MaterialsOf(Id p) const
  {
    const Id* base = this->NodeMaterials.data();
    return { base + this->NodeMaterialStart[p], base + this->NodeMaterialStart[p + 1] };
  }

  // The sorted distinct pairs of the triangles around u (all of them, or with `through`
  // >= 0, those also containing `through`).
  void PairsAround(Id u, Id through, std::vector<Id>& pairs) const;

  // The sorted neighbours of u.
  void NeighboursOf(Id u, std::vector<Id>& neighbours) const;

  LargeArray<V3> X;
  LargeArray<std::array<Id, 3>> Tri;
  LargeArray<std::array<Id, 3>> Keys;  // see NumberKeys
  LargeArray<std::uint8_t> OutOfFirst; // t's normal points out of material Keys[t][0]
  LargeArray<std::uint8_t> Corner;     // corner nodes and locked points: never move
  LargeArray<std::uint8_t> TriAlive, Alive;
  LargeArray<TriangleList> Around;
  LargeArray<Id> NodeMaterialStart, NodeMaterials; // see MaterialsOf

private:
  void NumberKeys(const long long* materials);
  void NumberNodeMaterials();
};
}
}

#endif
