// For whole programs (m3c, the benchmarks), which may choose how malloc behaves; the
// library leaves that to them.
#ifndef m3c_KeepFreedMemory_h
#define m3c_KeepFreedMemory_h

#include <cstdlib> // defines __GLIBC__ with the GNU C library

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace m3c
{
/// Makes malloc keep the memory a program frees (no unmapping of large blocks, no
/// trimming) for its later allocations. The filters allocate and free arrays of tens of
/// megabytes again and again (decimation, once per round); given back to the system,
/// every page of them is faulted in and zeroed anew, which on virtual machines costs
/// about a tenth of a decimation run. True when malloc accepted it (glibc only).
inline bool KeepFreedMemory()
{
#if defined(__GLIBC__)
  return mallopt(M_MMAP_THRESHOLD, 1 << 30) == 1 && mallopt(M_TRIM_THRESHOLD, 1 << 30) == 1;
#else
  return false;
#endif
}
}

#endif
