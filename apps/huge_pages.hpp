// glibc's malloc backs its heap with transparent huge pages only in a process that starts with
// the tunable glibc.malloc.hugetlb=1 (glibc 2.35 and later read GLIBC_TUNABLES once, at start-up;
// nothing can turn it on later). A check's frames are hundreds of planes below the size that
// images::PlaneAllocator maps itself (0.9 MB each at 640x360, the reference's readings layers),
// first touched page by page: 4 KiB page faults were a third of a check's time. So a command
// re-executes itself once, before anything else, with the tunable added to the environment
// (docs/PERFORMANCE.md, "Start-up").
#pragma once

namespace truelight::apps {

// Replaces the process with /proc/self/exe run on the same arguments and GLIBC_TUNABLES with
// glibc.malloc.hugetlb=1 added, where: a subcommand is named (not for --version or --help alone),
// the environment does not set that tunable already (=0 keeps the heap as it is), the kernel's
// transparent huge pages are not "never", and the build has no sanitizer (which has its own
// allocator). Returns where it does not, or where exec fails (the command runs as it is).
void reexecWithHugePageHeap(int argc, char** argv);

}  // namespace truelight::apps
