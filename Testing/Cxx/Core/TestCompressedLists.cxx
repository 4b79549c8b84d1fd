// The counting sorts of CompressedLists.h: ListByKeyInParallel in a counting type too
// narrow for its entries, and KeyedListsOf in its narrow and wide forms.
#include "CompressedLists.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace
{
// Item i under keys i % keys, (i + 1) % keys, ..., `each` of them, all different.
auto Spread(std::size_t keys, std::size_t each)
{
  return [keys, each](std::size_t i, auto&& visit)
  {
    for (std::size_t k = 0; k < each; ++k)
    {
      visit((i + k) % keys);
    }
  };
}

// The items under each key, sorted (the sort lists them in no particular order).
template <typename Lists>
std::vector<std::vector<std::size_t>> Sorted(const Lists& lists)
{
  std::vector<std::vector<std::size_t>> sorted(lists.NumberOfKeys());
  for (std::size_t key = 0; key < sorted.size(); ++key)
  {
    for (std::size_t at = lists.Begin(key); at < lists.Begin(key + 1); ++at)
    {
      sorted[key].push_back(lists.Item(at));
    }
    std::sort(sorted[key].begin(), sorted[key].end());
  }
  return sorted;
}

std::vector<std::vector<std::size_t>> Expected(
  std::size_t keys, std::size_t items, std::size_t each)
{
  std::vector<std::vector<std::size_t>> expected(keys);
  for (std::size_t i = 0; i < items; ++i)
  {
    for (std::size_t k = 0; k < each; ++k)
    {
      expected[(i + k) % keys].push_back(i);
    }
  }
  return expected;
}

TEST(CompressedLists, ListByKeyRefusesEntriesItsCountTypeCannotHold)
{
  std::vector<std::uint8_t> start, items;
  // 80 items under 3 keys each: 240 entries fit in 8 bits, 100 items (300 entries) do not.
  EXPECT_TRUE(m3c::ListByKeyInParallel(7, 80, Spread(7, 3), start, items));
  ASSERT_EQ(start.size(), 8u);
  EXPECT_EQ(start.back(), 240u);
  EXPECT_FALSE(m3c::ListByKeyInParallel(7, 100, Spread(7, 3), start, items));
}

TEST(CompressedLists, KeyedListsAreTheSameInTheNarrowAndTheWideType)
{
  m3c::KeyedListsOf<std::uint8_t> lists;
  lists.Build(7, 80, Spread(7, 3));
  EXPECT_TRUE(lists.IsNarrow());
  EXPECT_EQ(Sorted(lists), Expected(7, 80, 3));
  lists.Build(7, 100, Spread(7, 3)); // 300 entries: the wide type
  EXPECT_FALSE(lists.IsNarrow());
  EXPECT_EQ(Sorted(lists), Expected(7, 100, 3));
  lists.Build(5, 300, Spread(5, 1)); // item ids beyond 8 bits
  EXPECT_FALSE(lists.IsNarrow());
  EXPECT_EQ(Sorted(lists), Expected(5, 300, 1));
  lists.Build(7, 80, Spread(7, 3)); // and back
  EXPECT_TRUE(lists.IsNarrow());
  EXPECT_EQ(Sorted(lists), Expected(7, 80, 3));

  m3c::KeyedLists lists32;
  lists32.Build(1000, 5000, Spread(1000, 4));
  EXPECT_TRUE(lists32.IsNarrow());
  EXPECT_EQ(Sorted(lists32), Expected(1000, 5000, 4));
}
}
