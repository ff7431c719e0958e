#pragma once
// Advice to back a large, freshly allocated and not yet touched buffer by
// transparent huge pages (Linux madvise MADV_HUGEPAGE; a no-op elsewhere).
//
// Why: the eigen stage's Lanczos basis and the Sturm count's fronts are
// hundreds of MB that are written once, soon after allocation. First touch of
// a 4 KiB page costs a page fault; on virtual machines that is ~15 us per
// page (3.7 ms per MB: 0.75 s for the 100k-DOF basis of tools/bench), against
// ~0.1 ms per MB with 2 MiB pages where the kernel allows them
// (/sys/kernel/mm/transparent_hugepage/enabled = madvise or always).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>

#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace fmbd::fem {

/// Advises the 2 MiB-aligned interior of [data, data + bytes). Harmless if
/// refused; call before the buffer is first written.
inline void advise_huge_pages(void* data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHuge = std::uintptr_t(1) << 21;
  const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(data) + kHuge - 1) & ~(kHuge - 1);
  const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(kHuge - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

/// Re-executes the program once with glibc's malloc advising every large block
/// (its mmap'd chunks and heap growth) to transparent huge pages: the tunable
/// GLIBC_TUNABLES=glibc.malloc.hugetlb=1, which is read only at start-up. Buffers
/// allocated inside libraries (CHOLMOD's factor, Eigen's temporaries) then fault
/// 2 MiB at a time too: on the 85k-DOF tube of tools/bench 242k page faults
/// fall to 8k and the CPU time by 1.5 s of 11. Call first in main(); does
/// nothing when the tunable is already set or elsewhere than Linux; if exec
/// fails the program goes on as it is.
inline void reexec_with_huge_page_malloc(char** argv) {
#if defined(__linux__)
  const char* old = std::getenv("GLIBC_TUNABLES");
  if (old && std::strstr(old, "glibc.malloc.hugetlb")) return;
  const std::string tunables = old && *old ? std::string(old) + ":glibc.malloc.hugetlb=1" : "glibc.malloc.hugetlb=1";
  if (setenv("GLIBC_TUNABLES", tunables.c_str(), 1) != 0) return;
  execv("/proc/self/exe", argv);
#else
  (void)argv;
#endif
}

}  // namespace fmbd::fem
