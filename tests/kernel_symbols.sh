#!/usr/bin/env bash
# The one-definition rule across the kernel variants: every symbol an object built for VARIANT
# defines for the linker lives in ta::nn::VARIANT or ta_eigen_VARIANT (nn/kernels/variant.hpp), so
# no inline function or template instance built for one vector width can replace another's.
# Usage: kernel_symbols.sh VARIANT OBJECT...
set -euo pipefail
variant=$1
shift
[ $# -gt 0 ] || { echo "kernel_symbols: no objects for $variant" >&2; exit 1; }
status=0
for object in "$@"; do
  # global and weak definitions (nm's upper-case kinds, and V/W/u), demangled; the personality
  # routine's reference is the same in every file
  shared=$(nm --defined-only -C "$object" | awk '$2 ~ /^[A-Zuvw]$/' |
    grep -v -e "ta_eigen_${variant}::" -e "ta::nn::${variant}::" -e 'DW\.ref\.__gxx_personality_v0$' || true)
  count=$(nm --defined-only -C "$object" | grep -c -e "ta::nn::${variant}::" || true)
  if [ "$count" -eq 0 ]; then
    echo "$object: defines nothing in ta::nn::$variant (not built as that variant?)" >&2
    status=1
  fi
  if [ -n "$shared" ]; then
    echo "$object: symbols outside the $variant namespaces, which another variant could replace at link time:" >&2
    echo "$shared" | head -20 >&2
    status=1
  fi
done
[ $status -eq 0 ] && echo "kernel_symbols: $variant: $# objects, every shared symbol in its own namespaces"
exit $status
