// The fuzzers' input: bytes read one at a time; past the end it yields zeros, so that
// every input is a valid one.
#ifndef mmtest_ByteStream_h
#define mmtest_ByteStream_h

#include <cstddef>
#include <cstdint>

namespace mmtest
{
struct ByteStream
{
  const std::uint8_t* Data;
  std::size_t Size;
  std::uint8_t Next()
  {
    if (this->Size == 0)
    {
      return 0;
    }
    --this->Size;
    return *this->Data++;
  }
};
}

#endif
