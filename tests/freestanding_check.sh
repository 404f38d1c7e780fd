#!/usr/bin/env bash
# Fails when a freestanding library needs any symbol beyond the compiler's own support routines:
# no heap (operator new, malloc), no exceptions or RTTI (__cxa_*, typeinfo), no OS or libc I/O.
# Usage: freestanding_check.sh NM LIBRARY
set -euo pipefail
nm_tool="$1"
library="$2"
allowed='^(memcpy|memset|memmove|memcmp|strcmp|floor|floorf|sqrt|sqrtf|exp|expf|expm1|log1p|logf|erf|pow|__stack_chk_fail|__stack_chk_guard|__aeabi_[a-z0-9_]+|__(asan|ubsan|sanitizer|tsan)_[A-Za-z0-9_]+|_GLOBAL_OFFSET_TABLE_)$'
# Symbols one member of the archive takes from another are not external needs.
defined=$("$nm_tool" --defined-only --format=posix "$library" | awk 'NF >= 2 {print $1}' | sort -u)
undefined=$("$nm_tool" --undefined-only --format=posix "$library" | awk 'NF >= 2 && $2 == "U" {print $1}' |
  sort -u | comm -23 - <(printf '%s\n' "$defined"))
bad=$(printf '%s\n' "$undefined" | grep -Ev "$allowed" | grep -v '^$' || true)
count=$(printf '%s\n' "$undefined" | grep -vc '^$' || true)
if [ -n "$bad" ]; then
  echo "freestanding check: $library needs symbols outside the allowed set:"
  printf '  %s\n' $bad
  exit 1
fi
echo "freestanding check: $library needs only $count allowed symbols: $(echo $undefined)"
