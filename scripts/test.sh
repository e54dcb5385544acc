#!/usr/bin/env bash
# Every test in every build mode: GCC and Clang, -O0/-O2/-O3, -ffp-contract=fast and =off,
# ASan+UBSan (with float-divide-by-zero), packaging (find_package, add_subdirectory) and
# clang-tidy over src/. Installs what it needs first. Ends with a line "N passed, N failed".
#   RTRI_PRESETS="debug sanitize"  run only these presets (default: all of them)
set -uo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh test || exit 1

presets=${RTRI_PRESETS:-"debug gcc-o2 release release-nofma clang sanitize"}
pass=0 fail=0 failed=()
step() {  # step NAME COMMAND...: runs a step, counts it, keeps its log
  local name=$1; shift
  local log="build/logs/$name.log" start=$SECONDS
  mkdir -p build/logs
  local ok=1
  "$@" >"$log" 2>&1 || ok=0
  # Count ctest's tests where there are any ("x% tests passed, F tests failed out of N"), else the step.
  local line n f
  line=$(grep -E 'tests passed, [0-9]+ tests? failed out of [0-9]+' "$log" | tail -1)
  if [[ -n $line ]]; then
    n=$(sed -E 's/.* out of ([0-9]+).*/\1/' <<<"$line"); f=$(sed -E 's/.*passed, ([0-9]+) tests? failed.*/\1/' <<<"$line")
  else
    n=1; f=$((1 - ok))
  fi
  ((ok)) || ((f > 0)) || f=1   # a step that failed outside its tests (a build error) counts once
  pass=$((pass + n - f)); fail=$((fail + f))
  if ((ok)); then
    echo "PASS  $name  ($((SECONDS - start)) s)  ${line:-ok}"
  else
    failed+=("$name"); echo "FAIL  $name  ($((SECONDS - start)) s)  ${line:-}"; tail -n 60 "$log"
  fi
}
build_and_test() {
  cmake --preset "$1" && cmake --build --preset "$1" -j 2 && ctest --preset "$1" -j 2
}
has_v3=1
grep -qw fma /proc/cpuinfo && grep -qw avx2 /proc/cpuinfo || has_v3=0
for p in $presets; do
  if ((!has_v3)) && grep -A3 "\"name\": \"$p\"" CMakePresets.json | grep -q x86-64-v3; then
    echo "SKIP  $p  (this processor lacks AVX2/FMA, which x86-64-v3 needs)"; continue
  fi
  step "preset-$p" build_and_test "$p"
done
# libFuzzer smoke: the three fuzz targets (clang, ASan+UBSan), 20 s each from fuzz/corpus/.
step fuzz-smoke bash scripts/fuzz.sh --smoke
step clang-tidy clang-tidy --quiet tests/unit/compile/include_only.cpp -- -std=c++17 -Isrc

echo
echo "rtri: failed steps: ${failed[*]:-none}"
echo "$pass passed, $fail failed"
((fail == 0))
