// `return_freed_memory()`: with glibc's allocator, heap blocks that were freed but kept resident
// (below the mmap threshold, after the threshold was raised by a large freed block) leave the
// process's resident set; memory still in use stays intact. Elsewhere, and under AddressSanitizer
// (whose allocator is not glibc's), only that the call is harmless is checked.
#include <CGAL/Nonlocal_smoothing/internal/common/freed_memory.h>
#include "test_support.h"

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <vector>

namespace NL = CGAL::Nonlocal_smoothing::internal;

// The blocks escape through this, so that the compiler keeps every allocation.
char* volatile last_block = nullptr;

#if defined(__GLIBC__) && defined(__linux__) && !defined(__SANITIZE_ADDRESS__)
#define NONLOCAL_TEST_GLIBC_RSS 1
#include <unistd.h>
// Resident set, in bytes.
static double resident_bytes()
{
  std::ifstream statm("/proc/self/statm");
  double size = 0., resident = 0.;
  statm >> size >> resident;
  return resident * double(sysconf(_SC_PAGESIZE));
}
#endif

int main()
{
  const std::size_t block = std::size_t(1) << 20, blocks = 64;
  // A large mapped block, freed: glibc now serves blocks below its size from the heap.
  char* large = static_cast<char*>(std::malloc(8 * block));
  std::memset(large, 1, 8 * block);
  last_block = large;
  std::free(large);
  std::vector<char*> heap_blocks;
  for(std::size_t b = 0; b < blocks; ++b)
  {
    heap_blocks.push_back(static_cast<char*>(std::malloc(block)));
    std::memset(heap_blocks.back(), int(b), block);
    last_block = heap_blocks.back();
  }
  // A block in use above them keeps the heap's top from being trimmed by free() itself.
  char* kept = static_cast<char*>(std::malloc(block));
  std::memset(kept, 7, block);
  last_block = kept;
  for(std::size_t b = 0; b + 1 < blocks; ++b)
    std::free(heap_blocks[b]);
#ifdef NONLOCAL_TEST_GLIBC_RSS
  const double before = resident_bytes();
#endif
  NL::return_freed_memory();
#ifdef NONLOCAL_TEST_GLIBC_RSS
  const double after = resident_bytes();
  // Most of the 63 MB freed leave the resident set.
  NL_CHECK(before - after > 0.75 * double((blocks - 1) * block));
#endif
  // The blocks in use keep their contents.
  bool intact = true;
  for(std::size_t c = 0; c < block; ++c)
    intact = intact && kept[c] == 7 && heap_blocks.back()[c] == char(blocks - 1);
  NL_CHECK(intact);
  std::free(heap_blocks.back());
  std::free(kept);
  NL::return_freed_memory(); // nothing left to return: harmless
  return nonlocal_test_result();
}
