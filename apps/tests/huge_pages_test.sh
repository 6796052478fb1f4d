#!/usr/bin/env bash
# A command re-executes itself once with glibc's huge-page heap (apps/huge_pages.hpp), through
# the real binary under strace: one exec of /proc/self/exe with the same arguments and
# GLIBC_TUNABLES=glibc.malloc.hugetlb=1 added to what the user set; none for --version, none
# where the user set the tunable (=0 keeps the plain heap); the command's result unchanged; and
# glibc does ask the kernel for huge pages on the heap (madvise MADV_HUGEPAGE) where it did not.
# A sanitizer build (its allocator is the sanitizer's) must not re-execute at all.
# usage: huge_pages_test.sh TRUELIGHT SOURCE_DIR plain|sanitized   (exit 77: this kernel has no
# transparent huge pages, so nothing re-executes)
set -u
truelight=$1
source_dir=$2
build=$3
fail() { echo "FAIL: $*"; exit 1; }
command -v strace >/dev/null || fail "strace is missing (scripts/install-deps.sh installs it)"
if grep -q '\[never\]' /sys/kernel/mm/transparent_hugepage/enabled 2>/dev/null ||
  [ ! -r /sys/kernel/mm/transparent_hugepage/enabled ]; then
  echo "SKIP: transparent huge pages are off here"
  exit 77
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || fail "cannot enter $work"
scene=$source_dir/scenes/focused/spot_falloff.json

# traced NAME ARGS...: runs truelight ARGS under strace (execve with environments, madvise), the
# trace in NAME.trace; fails on an exit other than 0.
traced() {
  local name=$1
  shift
  strace -f -qq -v -s 4096 -e trace=execve,madvise -o "$name.trace" "$truelight" "$@" \
    >"$name.log" 2>&1 || fail "$name: truelight $* exited $?: $(cat "$name.log")"
}
execs() { grep -c 'execve(' "$1.trace"; }
hugepage_calls() { grep -c 'MADV_HUGEPAGE' "$1.trace"; }

unset GLIBC_TUNABLES
if [ "$build" = sanitized ]; then
  # LeakSanitizer stops the process's threads with ptrace, which strace holds: leaks are the
  # other tests' to find.
  export ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0
  traced plain render "$scene" --renderer rt --camera above --size 64x36 --out plain-out
  [ "$(execs plain)" = 1 ] || fail "a sanitizer build re-executed: $(execs plain) execs"
  echo "sanitizer build: no re-execution"
  echo PASS
  exit 0
fi
traced plain render "$scene" --renderer rt --camera above --size 64x36 --out plain-out
[ "$(execs plain)" = 2 ] || fail "render: $(execs plain) execs, expected 2: $(grep execve plain.trace | cut -c1-300)"
second=$(grep 'execve(' plain.trace | sed -n 2p)
case $second in
  *'execve("/proc/self/exe", ["'"$truelight"'", "render", "'"$scene"'", "--renderer", "rt", "--camera", "above", "--size", "64x36", "--out", "plain-out"]'*) ;;
  *) fail "the second exec is not /proc/self/exe on the same arguments: $second" ;;
esac
grep -q '"GLIBC_TUNABLES=glibc.malloc.hugetlb=1"' <<<"$second" ||
  fail "the second exec's environment has no GLIBC_TUNABLES=glibc.malloc.hugetlb=1: $second"
ls plain-out/*-rt.exr >/dev/null 2>&1 || fail "render wrote no EXR: $(ls plain-out)"

GLIBC_TUNABLES=glibc.malloc.arena_max=4 traced kept render "$scene" --renderer rt \
  --camera above --size 64x36 --out kept-out
grep 'execve(' kept.trace | sed -n 2p |
  grep -q '"GLIBC_TUNABLES=glibc.malloc.arena_max=4:glibc.malloc.hugetlb=1"' ||
  fail "the user's tunables were not kept: $(grep execve kept.trace | sed -n 2p)"

GLIBC_TUNABLES=glibc.malloc.hugetlb=0 traced off render "$scene" --renderer rt --camera above \
  --size 64x36 --out off-out
[ "$(execs off)" = 1 ] || fail "with the tunable set by the user, $(execs off) execs, expected 1"
cmp -s plain-out/*-rt.png off-out/*-rt.png || fail "the render differs with the huge-page heap"
[ "$(hugepage_calls plain)" -gt "$(hugepage_calls off)" ] ||
  fail "glibc asked for no more huge pages with the tunable ($(hugepage_calls plain)) than" \
    "without ($(hugepage_calls off))"

traced version --version
[ "$(execs version)" = 1 ] || fail "--version: $(execs version) execs, expected 1"
echo "render: re-executed once with the huge-page heap ($(hugepage_calls plain) madvise" \
  "MADV_HUGEPAGE calls, $(hugepage_calls off) without), the same image; --version and a" \
  "user's own setting: no re-execution"
echo PASS
