// The closure count of MaterialClosure.h on hand-made cells: closed and consistently
// oriented parts count 0, each defect its unmatched directed edges (2D: points), for small
// point ids (packed keys) and large or negative ones alike.
#include "HandMadeCells.h"
#include "MaterialClosure.h"

#include <gtest/gtest.h>

#include <cstddef>
#include <utility>
#include <vector>

namespace
{
using Counts = std::vector<std::pair<long long, std::size_t>>;

using mmtest::Cells;
using mmtest::TwoTetrahedra;

Counts Unmatched(const Cells& cells, long long background = 0)
{
  return m3c::CountUnmatchedEdges(
    cells.Points.data(), cells.Size, cells.Count(), cells.Labels.data(), background);
}

Cells Shifted(Cells cells, long long shift)
{
  for (long long& id : cells.Points)
  {
    id += shift;
  }
  return cells;
}
}

TEST(MaterialClosure, ClosedPartsCountNoUnmatchedEdges)
{
  EXPECT_EQ(Unmatched(TwoTetrahedra()), (Counts{ { 1, 0 }, { 2, 0 } }));
  // The background may be any label; it is never listed.
  Cells cells = TwoTetrahedra();
  for (long long& label : cells.Labels)
  {
    label = label == 0 ? 7 : label;
  }
  EXPECT_EQ(Unmatched(cells, 7), (Counts{ { 1, 0 }, { 2, 0 } }));
}

TEST(MaterialClosure, ComponentOneSeesItsCellReversed)
{
  Cells cells = TwoTetrahedra();
  // Material 1's outer faces written inward, with the labels swapped: still closed.
  for (std::size_t c = 4; c < 7; ++c)
  {
    std::swap(cells.Points[3 * c + 1], cells.Points[3 * c + 2]);
    std::swap(cells.Labels[2 * c], cells.Labels[2 * c + 1]);
  }
  EXPECT_EQ(Unmatched(cells), (Counts{ { 1, 0 }, { 2, 0 } }));
}

TEST(MaterialClosure, DefectsCountTheirUnmatchedEdges)
{
  // A flipped face: its three edges run the same way as its neighbours', 2 each.
  Cells flipped = TwoTetrahedra();
  std::swap(flipped.Points[3 * 4 + 1], flipped.Points[3 * 4 + 2]);
  EXPECT_EQ(Unmatched(flipped), (Counts{ { 1, 6 }, { 2, 0 } }));

  // A missing face leaves a hole of three edges.
  Cells holed = TwoTetrahedra();
  holed.Points.resize(3 * 6);
  holed.Labels.resize(2 * 6);
  EXPECT_EQ(Unmatched(holed), (Counts{ { 1, 3 }, { 2, 0 } }));

  // The shared face labelled for material 1 only opens material 2 (and closes 1).
  Cells unshared = TwoTetrahedra();
  unshared.Labels[2 * 3 + 1] = 0;
  EXPECT_EQ(Unmatched(unshared), (Counts{ { 1, 0 }, { 2, 3 } }));
}

TEST(MaterialClosure, LargeAndNegativeIdsCountAsSmallOnes)
{
  // Ids of 2^31 and more, or below 0, do not pack into one key and take the wide path.
  for (const long long shift : { 1LL << 31, 1LL << 40, -3LL })
  {
    EXPECT_EQ(Unmatched(Shifted(TwoTetrahedra(), shift)), (Counts{ { 1, 0 }, { 2, 0 } }));
    Cells holed = Shifted(TwoTetrahedra(), shift);
    holed.Points.resize(3 * 6);
    holed.Labels.resize(2 * 6);
    EXPECT_EQ(Unmatched(holed), (Counts{ { 1, 3 }, { 2, 0 } }));
  }
}

TEST(MaterialClosure, SegmentsCountUnbalancedPoints)
{
  // A square loop of material 5 against the background, and an open path of material 3.
  Cells cells;
  cells.Size = 2;
  cells.Add({ 0, 1 }, 5, 0);
  cells.Add({ 1, 2 }, 5, 0);
  cells.Add({ 3, 2 }, 0, 5); // written backward, seen forward by material 5
  cells.Add({ 3, 0 }, 5, 0);
  cells.Add({ 10, 11 }, 3, 0);
  cells.Add({ 11, 12 }, 3, 0);
  EXPECT_EQ(Unmatched(cells), (Counts{ { 3, 2 }, { 5, 0 } }));
  EXPECT_EQ(Unmatched(Shifted(cells, 1LL << 33)), (Counts{ { 3, 2 }, { 5, 0 } }));
}

TEST(MaterialClosure, NoCellsOrAnotherCellSizeGiveNothing)
{
  Cells cells = TwoTetrahedra();
  EXPECT_TRUE(m3c::CountUnmatchedEdges(cells.Points.data(), 3, 0, cells.Labels.data(), 0).empty());
  EXPECT_TRUE(m3c::CountUnmatchedEdges(cells.Points.data(), 4, 1, cells.Labels.data(), 0).empty());
  // Only background labels: no material to list.
  Cells background;
  background.Add({ 0, 1, 2 }, 0, 0);
  EXPECT_TRUE(Unmatched(background).empty());
}
