// Large allocations on transparent huge pages. A 2-hour 100 Hz dive keeps a few hundred MB of
// per-row vectors (the log, the grid, the attitude tape, the track); on a kernel whose THP mode
// is `madvise` (Debian's default) each of them is first touched 4 KiB at a time: 226,000 page
// faults for one `divenav process`, a third of its CPU time (perf: exc_page_fault, memset and
// memmove into fresh pages). Asking for huge pages on every block of at least 4 MiB cuts the
// faults to about 15,000 and the command's user + system time by about 40 %
// (docs/benchmarks.md, "Whole process"). This replaces the global operator new of the divenav
// program only (not of the libraries' tests): malloc as before, then madvise(MADV_HUGEPAGE) on
// the whole 2 MiB pages inside the block — the block stays malloc's, so delete is plain free,
// and a kernel without THP ignores the advice.
// Not under AddressSanitizer, whose own operator new finds mismatched new/delete.
#if defined(__SANITIZE_ADDRESS__)
#define DIVENAV_HUGE_PAGE_NEW 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define DIVENAV_HUGE_PAGE_NEW 0
#endif
#endif
#ifndef DIVENAV_HUGE_PAGE_NEW
#define DIVENAV_HUGE_PAGE_NEW 1
#endif

#if DIVENAV_HUGE_PAGE_NEW
#include <sys/mman.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>

namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;
constexpr std::size_t kAdviseFrom = std::size_t{4} << 20;

void advise_huge_pages(void* block, std::size_t bytes) {
  const auto begin = reinterpret_cast<std::uintptr_t>(block);
  const std::uintptr_t first = (begin + kHugePage - 1) & ~(kHugePage - 1);
  const std::uintptr_t last = (begin + bytes) & ~(kHugePage - 1);
  if (last > first) {
    // Advice only: a refusal (no THP, a locked-down kernel) leaves ordinary pages.
    (void)madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
  }
}

void* allocate(std::size_t bytes) {
  void* block = std::malloc(bytes == 0 ? 1 : bytes);
  if (block != nullptr && bytes >= kAdviseFrom) advise_huge_pages(block, bytes);
  return block;
}

}  // namespace

void* operator new(std::size_t bytes) {
  if (void* block = allocate(bytes)) return block;
  throw std::bad_alloc();
}
void* operator new[](std::size_t bytes) {
  if (void* block = allocate(bytes)) return block;
  throw std::bad_alloc();
}
void* operator new(std::size_t bytes, const std::nothrow_t&) noexcept {
  return allocate(bytes);
}
void* operator new[](std::size_t bytes, const std::nothrow_t&) noexcept {
  return allocate(bytes);
}
void operator delete(void* block) noexcept {
  std::free(block);
}
void operator delete[](void* block) noexcept {
  std::free(block);
}
void operator delete(void* block, std::size_t) noexcept {
  std::free(block);
}
void operator delete[](void* block, std::size_t) noexcept {
  std::free(block);
}
void operator delete(void* block, const std::nothrow_t&) noexcept {
  std::free(block);
}
void operator delete[](void* block, const std::nothrow_t&) noexcept {
  std::free(block);
}
#endif  // DIVENAV_HUGE_PAGE_NEW
