// The union-find of DisjointSets.h: the sets and their roots (the smallest element) do not
// depend on the order of the joins nor on how many threads make them.
#include "DisjointSets.h"

#include <vtkSMPTools.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <random>
#include <utility>
#include <vector>

namespace
{
using Joins = std::vector<std::pair<std::size_t, std::size_t>>;

// Random joins among `size` elements, fewer than elements so that several sets remain.
Joins RandomJoins(std::size_t size, std::size_t count, unsigned seed)
{
  std::mt19937 random(seed);
  std::uniform_int_distribution<std::size_t> element(0, size - 1);
  Joins joins(count);
  for (auto& join : joins)
  {
    join = { element(random), element(random) };
  }
  return joins;
}

// The root of every element after the joins, made by one thread in order.
std::vector<std::size_t> RootsInOrder(std::size_t size, const Joins& joins)
{
  m3c::DisjointSets sets(size);
  for (const auto& [a, b] : joins)
  {
    sets.Join(a, b);
  }
  std::vector<std::size_t> roots(size);
  for (std::size_t i = 0; i < size; ++i)
  {
    roots[i] = sets.Root(i);
  }
  return roots;
}

// The same sets found by a plain flood over the joins: each element's smallest
// reachable element.
std::vector<std::size_t> SmallestReachable(std::size_t size, const Joins& joins)
{
  std::vector<std::vector<std::size_t>> next(size);
  for (const auto& [a, b] : joins)
  {
    next[a].push_back(b);
    next[b].push_back(a);
  }
  std::vector<std::size_t> smallest(size, size);
  for (std::size_t start = 0; start < size; ++start)
  {
    if (smallest[start] != size)
    {
      continue; // already reached from a smaller element
    }
    std::vector<std::size_t> stack{ start };
    smallest[start] = start;
    while (!stack.empty())
    {
      const std::size_t at = stack.back();
      stack.pop_back();
      for (const std::size_t to : next[at])
      {
        if (smallest[to] == size)
        {
          smallest[to] = start;
          stack.push_back(to);
        }
      }
    }
  }
  return smallest;
}
}

TEST(DisjointSets, RootsAreTheSmallestElementOfEachSet)
{
  const std::size_t size = 5000;
  const Joins joins = RandomJoins(size, 3000, 7);
  EXPECT_EQ(RootsInOrder(size, joins), SmallestReachable(size, joins));
}

TEST(DisjointSets, TheSetsDoNotDependOnTheOrderOrTheThreadsOfTheJoins)
{
  const std::size_t size = 200000;
  Joins joins = RandomJoins(size, 150000, 11);
  const std::vector<std::size_t> expected = RootsInOrder(size, joins);
  std::reverse(joins.begin(), joins.end());
  EXPECT_EQ(RootsInOrder(size, joins), expected);

  m3c::DisjointSets sets(size);
  vtkSMPTools::For(0, joins.size(),
    [&](std::size_t first, std::size_t past)
    {
      for (std::size_t j = first; j < past; ++j)
      {
        sets.Join(joins[j].first, joins[j].second);
      }
    });
  std::vector<std::size_t> roots(size);
  vtkSMPTools::For(0, size,
    [&](std::size_t first, std::size_t past)
    {
      for (std::size_t i = first; i < past; ++i)
      {
        roots[i] = sets.Root(i);
      }
    });
  EXPECT_EQ(roots, expected);
}
