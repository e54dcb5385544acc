#!/usr/bin/env bash
# Fuzz campaigns with libFuzzer over rtri's three targets (fuzz/, docs/fuzzing.md).
#
#   scripts/fuzz.sh [--time S] [--jobs N] [--parallel P] [--targets "robustness differential parity"]
#                   [--build DIR] [--header-dir DIR] [--no-merge] [--smoke]
#
#   --time S       seconds per target (default 600)
#   --jobs N       libFuzzer -jobs=N -workers=N per target (default 1)
#   --parallel P   run P targets at a time (default 1: one after another)
#   --build DIR    build directory (default build/fuzz, the `fuzz` preset)
#   --header-dir D compile the targets against D/rtri.hpp instead of src/rtri.hpp (a snapshot or
#                  a planted-bug copy; it must be an absolute path)
#   --out DIR      where logs and findings go (default build: build/fuzz-logs, build/fuzz-findings)
#   --keep-going   libFuzzer's fork mode (-fork=N -ignore_crashes=1 ...) instead of -jobs/-workers:
#                  the campaign goes on after a finding (a job of -jobs mode stops at its first)
#   --from-empty   start from an empty corpus (not fuzz/corpus/<target>/): planted-bug timings
#   --no-merge     leave fuzz/corpus/ untouched
#   --coverage     no fuzzing: replay fuzz/corpus/<target>/ through a clang source-coverage build
#                  (-fprofile-instr-generate -fcoverage-mapping) and print llvm-cov's region, line
#                  and branch coverage of rtri.hpp per target
#   --smoke        the CI smoke: 20 s per target, 1 job, the three targets at once (--parallel 3),
#                  no merge, seeded with the seed-* and finding-* files only (ctest replays the
#                  whole corpus); fails on any finding
#
# Each target runs from a scratch corpus seeded with fuzz/corpus/<target>/ and the dictionary
# fuzz/specials.dict; afterwards the new inputs that add coverage are merged into
# fuzz/corpus/<target>/ (libFuzzer -merge=1). Findings (crash-*, timeout-*, oom-*) are kept in
# build/fuzz-findings/<target>/; each one must become a corpus input and a GoogleTest regression
# case (docs/fuzzing.md § findings). Logs: build/fuzz-logs/<target>/.
# The last lines are a table: executions, exec/s, coverage (libFuzzer's cov: edges and ft:
# features), corpus size before → after, findings, per target.
set -uo pipefail
# The whole script is one function, parsed before it runs: editing this file while a long
# campaign runs cannot change what the running campaign does.
main() {
cd "$(dirname "$0")/.."
root=$PWD

time_s=600 jobs=1 parallel=1 targets="robustness differential parity" build="" header="" merge=1 smoke=0 out=build keep_going=0 from_empty=0 coverage=0
while (($#)); do
  case $1 in
    --time) time_s=$2; shift ;;
    --jobs) jobs=$2; shift ;;
    --parallel) parallel=$2; shift ;;
    --targets) targets=$2; shift ;;
    --build) build=$2; shift ;;
    --header-dir) header=$2; shift ;;
    --out) out=$2; shift ;;
    --keep-going) keep_going=1 ;;
    --from-empty) from_empty=1; merge=0 ;;
    --coverage) coverage=1 ;;
    --no-merge) merge=0 ;;
    --smoke) smoke=1; time_s=20; jobs=1; merge=0; parallel=3 ;;
    -h|--help) sed -n '2,/^set -uo/p' "$0" | sed '$d'; exit 0 ;;
    *) echo "fuzz.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done

# ---- Coverage of the corpora (no fuzzing) ------------------------------------------------------
if ((coverage)); then
  cov=$(realpath -m "${build:-build/fuzz-coverage}")
  mkdir -p "$cov"
  hdr=${header:-$root/src}
  for t in $targets; do
    clang++ -std=c++17 -O1 -fprofile-instr-generate -fcoverage-mapping -I"$hdr" -Isrc -Itests/oracle \
      -Itests/property -Itests/support "fuzz/$t.cpp" fuzz/replay_main.cpp -o "$cov/cov_$t" || exit 1
    LLVM_PROFILE_FILE="$cov/$t.profraw" "$cov/cov_$t" "fuzz/corpus/$t" 2>/dev/null | tail -1
    llvm-profdata merge -sparse "$cov/$t.profraw" -o "$cov/$t.profdata" || exit 1
    echo "== $t: coverage of $hdr/rtri.hpp by fuzz/corpus/$t/ ($(find "fuzz/corpus/$t" -type f | wc -l) inputs)"
    llvm-cov report "$cov/cov_$t" -instr-profile="$cov/$t.profdata" "$hdr/rtri.hpp" | sed -n '1,3p;$p'
  done
  exit 0
fi

# ---- Build ------------------------------------------------------------------------------------
if [[ -z $build ]]; then
  build=build/fuzz
  cmake --preset fuzz -DRTRI_FUZZ_HEADER_OVERRIDE="$header" >/dev/null || exit 1
else
  cmake -S . -B "$build" -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DRTRI_BUILD_FUZZ=ON -DRTRI_BUILD_TESTS=OFF -DRTRI_BUILD_EXAMPLES=OFF -DRTRI_INSTALL=OFF \
    -DRTRI_FUZZ_HEADER_OVERRIDE="$header" >/dev/null || exit 1
fi
build=$(realpath -m "$build")
out=$(realpath -m "$out")
tlist=()
for t in $targets; do tlist+=("rtri_fuzz_$t"); done
cmake --build "$build" -j 2 --target "${tlist[@]}" >/dev/null || { cmake --build "$build" -j 1 --target "${tlist[@]}"; exit 1; }

# ---- Run one target ---------------------------------------------------------------------------
run_target() {  # run_target NAME: fuzz, merge, write build/fuzz-logs/NAME/summary
  local t=$1
  local bin="$build/fuzz/rtri_fuzz_$t"
  local logs="$out/fuzz-logs/$t" findings="$out/fuzz-findings/$t" corpus="$root/fuzz/corpus/$t"
  rm -rf "$logs"; mkdir -p "$logs" "$findings" "$corpus"
  local work="$logs/corpus"
  mkdir -p "$work"
  local before after
  before=$(find "$corpus" -type f | wc -l)
  local start=$SECONDS
  # -jobs/-workers: libFuzzer runs the jobs in child processes, each writing fuzz-<n>.log here.
  # Fork mode: the parent restarts short child runs and reports totals in its own log.
  local par=(-jobs="$jobs" -workers="$jobs")
  ((keep_going)) && par=(-fork="$jobs" -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1)
  local seeds=("$corpus")
  ((from_empty)) && seeds=()
  if ((smoke)); then  # only the hand-written seeds and the findings: libFuzzer's start-up replay of
    seeds=()          # the whole corpus alone can exceed the smoke's time (ctest replays it all)
    find "$corpus" -type f \( -name 'seed-*' -o -name 'finding-*' \) -exec cp {} "$work/" \;
  fi
  (cd "$logs" && "$bin" "$work" "${seeds[@]}" -dict="$root/fuzz/specials.dict" -max_total_time="$time_s" \
     "${par[@]}" -print_final_stats=1 -artifact_prefix="$findings/" >"$logs/driver.log" 2>&1)
  local elapsed=$((SECONDS - start))
  local execs=0 eps=0 cov=0 ft=0
  for f in "$logs"/fuzz-*.log; do
    [[ -f $f ]] || continue
    local e r c x
    e=$(grep -E '^stat::number_of_executed_units' "$f" | tail -1 | awk '{print $2}')
    r=$(grep -E '^stat::average_exec_per_sec' "$f" | tail -1 | awk '{print $2}')
    c=$(grep -oE 'cov: [0-9]+' "$f" | tail -1 | awk '{print $2}')
    x=$(grep -oE 'ft: [0-9]+' "$f" | tail -1 | awk '{print $2}')
    execs=$((execs + ${e:-0})); eps=$((eps + ${r:-0}))
    ((${c:-0} > cov)) && cov=${c:-0}
    ((${x:-0} > ft)) && ft=${x:-0}
  done
  if ((keep_going)); then  # "#N: cov: C ft: F corp: K exec/s: R oom/timeout/crash: a/b/c time: Ts ..."
    local last
    last=$(grep -E '^#[0-9]+: cov: ' "$logs/driver.log" | tail -1)
    execs=$(sed -E 's/^#([0-9]+):.*/\1/' <<<"$last"); eps=$(sed -E 's/.*exec\/s:? ([0-9]+).*/\1/' <<<"$last")
    cov=$(sed -E 's/.* cov: ([0-9]+).*/\1/' <<<"$last"); ft=$(sed -E 's/.* ft: ([0-9]+).*/\1/' <<<"$last")
  fi
  if ((merge)); then
    "$bin" -merge=1 "$corpus" "$work" -dict="$root/fuzz/specials.dict" >"$logs/merge.log" 2>&1
  fi
  after=$(find "$corpus" -type f | wc -l)
  local nfind
  nfind=$(find "$findings" -type f \( -name 'crash-*' -o -name 'timeout-*' -o -name 'oom-*' -o -name 'leak-*' \) | wc -l)
  printf '%-13s %6ss %12s %9s %7s %7s %6s -> %-6s %s\n' "$t" "$elapsed" "$execs" "$eps" "$cov" "$ft" \
    "$before" "$after" "$nfind" >"$logs/summary"
}

rm -rf "$out/fuzz-findings"
pids=()
running=0
for t in $targets; do
  run_target "$t" &
  pids+=($!)
  running=$((running + 1))
  if ((running >= parallel)); then wait -n; running=$((running - 1)); fi
done
wait

echo
echo "rtri fuzz: $time_s s per target, -jobs=$jobs -workers=$jobs, $parallel at a time${header:+, header $header/rtri.hpp}"
printf '%-13s %7s %12s %9s %7s %7s %16s %s\n' target time execs exec/s cov ft "corpus" findings
fail=0
for t in $targets; do
  cat "$out/fuzz-logs/$t/summary"
  n=$(awk '{print $NF}' "$out/fuzz-logs/$t/summary")
  if ((n > 0)); then
    fail=1
    for f in "$out/fuzz-findings/$t"/*; do echo "  finding: $f"; done
    grep -h -A14 'rtri fuzz' "$out/fuzz-logs/$t"/fuzz-*.log | head -40
  fi
done
((fail == 0))
}
main "$@"; exit $?
