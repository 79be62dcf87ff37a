// Heap bytes in use, for the tests that prove memory stays bounded: small blocks and the ones
// glibc maps on their own (a large array). Under AddressSanitizer (scripts/test --sanitize)
// glibc's allocator is not the one in use, and its figures stay at zero: the sanitizer's allocator
// counts instead.
#pragma once

#include <malloc.h>

#include <cstddef>

#if defined(__SANITIZE_ADDRESS__)
// The sanitizer runtime's public interface (sanitizer/allocator_interface.h, which gcc does not
// ship; the runtime exports the function).
extern "C" std::size_t __sanitizer_get_current_allocated_bytes();
#endif

inline std::size_t heap_in_use() {
#if defined(__SANITIZE_ADDRESS__)
  return __sanitizer_get_current_allocated_bytes();
#else
  const struct mallinfo2 info = mallinfo2();
  return info.uordblks + info.hblkhd;
#endif
}
