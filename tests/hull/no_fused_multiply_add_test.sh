#!/usr/bin/env bash
# The hull library holds no fused multiply-add instruction. Its kernel is compiled for AVX-512, AVX2 and
# baseline x86-64 (target_clones in hull/src/hydrostatics.cpp) and the loader picks one by the CPU; a
# multiply-add rounds once where the baseline code rounds twice, so one contracted expression in the AVX-512
# clone would make the index depend on the machine. hull/CMakeLists.txt compiles that file with
# -ffp-contract=off; this test fails if that flag is lost (or another clone or flag brings FMA in).
# Usage: no_fused_multiply_add_test.sh OBJDUMP LIBRARY
set -euo pipefail
objdump=$1; lib=$2
fma='[[:space:]]v?f(n)?m(add|sub|addsub|subadd)[0-9]{3}[sp][sd][[:space:]]'  # vfmadd231sd, vfnmsub132pd, …
found=$("$objdump" -d --no-show-raw-insn "$lib" | grep -E "$fma" || true)
if [ -n "$found" ]; then
  echo "$lib: $(wc -l <<<"$found") fused multiply-add instructions (the clones would round differently):"
  head -5 <<<"$found"
  exit 1
fi
echo "$lib: no fused multiply-add"
