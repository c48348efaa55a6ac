// The allocator settings the library runs with, set when it is loaded (glibc): blocks up to 32 MB
// come from the heap, and up to 128 MB of freed memory stays in the process for the next
// operation. With glibc's adaptive defaults an operation's speed depended on what the process had
// done before: a sqrt(3) step of 20480 triangles took 12.7 ms of CPU as a process' first
// operation (1600 fresh pages a step) and 3.1 ms after a drag; with these settings 3.1 ms either
// way (docs/performance.md). Larger blocks (volumes) are still mapped and given back when freed.
#include <cstdlib> // defines __GLIBC__ with glibc

#if defined(__GLIBC__)
#include <malloc.h>

namespace {

struct AllocatorSettings
{
  AllocatorSettings()
  {
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 128 << 20);
  }
} const settings;

} // namespace
#endif
