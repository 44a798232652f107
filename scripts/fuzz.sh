#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz preset: clang, fuzzer+ASan+UBSan) and runs each from its
# committed seed corpus, then prints executions and crashes per target.
#   scripts/fuzz.sh                 # 10^6 executions per target
#   scripts/fuzz.sh -n 100000 mesh_ase  # N executions of the named targets only
#   scripts/fuzz.sh -t 30           # 30 s per target (what .ci/run does)
#   scripts/fuzz.sh -n 1000000 -t 3600 png_reader  # whichever comes first
# New inputs go to build/fuzz/corpus/<target>/ (the committed corpus is only read); a crash
# leaves its reproducer in build/fuzz/crashes/<target>/: commit it to fuzz/corpus/<target>/
# and add the regression test (fuzz/README.md). Exit 1 if any target crashed.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
runs="" seconds=""
while getopts "n:t:" opt; do
  case $opt in
    n) runs=$OPTARG ;;
    t) seconds=$OPTARG ;;
    *) echo "usage: $0 [-n RUNS] [-t SECONDS] [TARGET...]" >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(png_reader compare mesh_ase mesh_obj toml_scene expression)

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz --parallel "$(nproc)" --target "${targets[@]/#/fuzz_}"  # only these

# Leaks inside third-party libraries (assimp keeps importer state) are theirs, not findings:
# the same suppression list as the sanitizer pass.
export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizers/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
[ -n "$runs$seconds" ] || runs=1000000
limit=()
[ -z "$runs" ] || limit+=(-runs="$runs")
[ -z "$seconds" ] || limit+=(-max_total_time="$seconds")
failed=0
summary=()
for t in "${targets[@]}"; do
  exe=$PWD/build/fuzz/fuzz/fuzz_$t work=$PWD/build/fuzz/corpus/$t crashes=$PWD/build/fuzz/crashes/$t
  [ -x "$exe" ] || { echo "fuzz: no target $t" >&2; exit 2; }
  mkdir -p "$work" "$crashes"
  log=build/fuzz/$t.log
  start=$(date +%s)
  # Absolute paths: the compare target works in its own scratch folder. -timeout: one input taking this long is a hang (a bug). The committed corpus comes after
  # the working one, so new inputs land in build/.
  status=0
  "$exe" "${limit[@]}" -timeout=25 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$crashes/" "$work" "$PWD/fuzz/corpus/$t" >"$log" 2>&1 || status=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  elapsed=$(($(date +%s) - start))
  crashed=$(sed -n 's/.*Test unit written to //p' "$log" | tail -1)
  if [ "$status" -ne 0 ]; then
    failed=1
    summary+=("$(printf '%-11s %10s executions %5s s  CRASH (exit %s): %s\n' "$t" "${execs:-?}" \
      "$elapsed" "$status" "${crashed:-see $log}")")
    grep -m1 -E '^==[0-9]+==ERROR|runtime error|deadly signal|timeout|out-of-memory' "$log" >&2 || true
  else
    summary+=("$(printf '%-11s %10s executions %5s s  %6s/s  0 crashes' "$t" "${execs:-?}" \
      "$elapsed" "$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)")")
  fi
done
echo "fuzz: ${runs:+$runs runs}${runs:+${seconds:+ or }}${seconds:+$seconds s} per target"
printf '%s\n' "${summary[@]}"
exit $failed
