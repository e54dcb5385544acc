#!/usr/bin/env bash
# Instructions per test of fast, exact and watertight mode (default options), and of the branch-free
# Möller–Trumbore reference (bench/mt_branchfree.hpp), from callgrind (valgrind cannot decode AVX-512,
# so the build is -march=x86-64-v3). Counts only the kernel loop (run_kernel), so generating the
# cases is not included. Usage: [RTRI_PRECISIONS=float] bench/instructions.sh [family ...]   (default: typical)
set -euo pipefail
cd "$(dirname "$0")/.."
command -v valgrind >/dev/null || { echo "needs valgrind (apt-get install valgrind)"; exit 2; }
build=build/instructions
cmake -S . -B $build -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS="-march=x86-64-v3" \
      -DRTRI_BUILD_BENCH=ON -DRTRI_BUILD_TESTS=OFF -DRTRI_BUILD_EXAMPLES=OFF >/dev/null
cmake --build $build --target instructions >/dev/null
n=20000
printf '| family | precision | fast instr/test | exact instr/test | exact/fast | watertight instr/test | watertight/fast | mt_branchfree instr/test |\n|---|---|---:|---:|---:|---:|---:|---:|\n'
for fam in "${@:-typical}"; do
  for prec in ${RTRI_PRECISIONS:-float double}; do
    declare -A ipt=()
    for k in fast exact watertight mt_branchfree; do
      out=$(mktemp)
      # '*run_kernel*)' and not '*run_kernel*': GCC moves the call of the cold exact fallback into
      # a part "run_kernel... [clone .cold]", and entering that part would toggle collection off.
      valgrind --tool=callgrind --callgrind-out-file="$out" --toggle-collect='*run_kernel*)' \
        $build/bench/instructions "$fam" "$prec" "$k" $n >/dev/null 2>&1
      total=$(callgrind_annotate "$out" 2>/dev/null | awk '/PROGRAM TOTALS/ {gsub(",", "", $1); print $1}')
      ipt[$k]=$(awk -v t="$total" -v n=$n 'BEGIN {printf "%.0f", t / n}')
      rm -f "$out"
    done
    printf '| %s | %s | %s | %s | %s | %s | %s | %s |\n' "$fam" "$prec" "${ipt[fast]}" "${ipt[exact]}" \
      "$(awk -v a="${ipt[exact]}" -v b="${ipt[fast]}" 'BEGIN {printf "%.2f", a / b}')" "${ipt[watertight]}" \
      "$(awk -v a="${ipt[watertight]}" -v b="${ipt[fast]}" 'BEGIN {printf "%.2f", a / b}')" "${ipt[mt_branchfree]}"
  done
done
