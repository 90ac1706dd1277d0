#!/usr/bin/env bash
# fuzz.sh: coverage-guided fuzzing (libFuzzer, clang's ASan + UBSan) of every file parser.
#
#   deploy/fuzz.sh [--build-dir DIR] [--no-build | --build-only] [--only TARGET] [--out DIR]
#                  [SECONDS]
#
# Builds the fuzz targets (tests/fuzz) into their own clang build dir (default
# build/fuzz, or TACIT_FUZZ_BUILD_DIR), then fuzzes each target for SECONDS (default 600, the
# issue's 10 minutes per parser), one after the other, from the shipped files in deploy/ and
# the seeds and regression inputs in tests/fuzz/corpus/<target>/. Hangs (-timeout=10) and
# memory (-rss_limit_mb, -malloc_limit_mb) count as findings like crashes. The working
# corpus grows under OUT/corpus/<target> (default OUT: <build-dir>/fuzz/run), findings go
# to OUT/artifacts/<target>/, logs to OUT/logs/. Prints one summary line per target; exits 1
# if any target found something, 2 on bad usage.
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD=${TACIT_FUZZ_BUILD_DIR:-${TACIT_BUILD_DIR:-"$ROOT/build"}/fuzz}
OUT="" ONLY="" BUILD_IT=1 RUN_IT=1 SECONDS_PER_TARGET=600
# One input of any of these parsers takes milliseconds; 10 s is a hang even on a machine so
# loaded that a 5 s limit fired on an input that runs in 5 ms (a false alarm seen in a run).
TIMEOUT_S=${TACIT_FUZZ_TIMEOUT_S:-10} RSS_LIMIT_MB=1024 MALLOC_LIMIT_MB=512

die() { printf 'fuzz.sh: %s\n' "$*" >&2; exit 2; }
while [ $# -gt 0 ]; do
  case "$1" in
    --build-dir) BUILD=${2:?--build-dir needs a value}; shift 2 ;;
    --no-build) BUILD_IT=0; shift ;;
    --build-only) RUN_IT=0; shift ;;
    --only) ONLY=${2:?--only needs a target}; shift 2 ;;
    --out) OUT=${2:?--out needs a value}; shift 2 ;;
    -h | --help) sed -n '2,16p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) die "unknown option $1" ;;
    *) [[ "$1" =~ ^[0-9]+$ ]] && [ "$1" -gt 0 ] || die "seconds must be a positive integer, got '$1'"
       SECONDS_PER_TARGET=$1; shift ;;
  esac
done
OUT=${OUT:-"$BUILD/fuzz/run"}

# Each target and where its seeds come from (besides tests/fuzz/corpus/<target>/).
declare -A SEEDS=(
  [fuzz_scenario]="$ROOT/deploy/scenarios"
  [fuzz_agent_config]="$ROOT/deploy/agents"
  [fuzz_condition]=""
  [fuzz_case_base]="$ROOT/deploy/casebases"
  [fuzz_training_log]=""
  [fuzz_colour_table]="$ROOT/deploy/perception"
)
TARGETS=(fuzz_scenario fuzz_agent_config fuzz_condition fuzz_case_base fuzz_training_log
  fuzz_colour_table)
if [ -n "$ONLY" ]; then
  [ -n "${SEEDS[$ONLY]+x}" ] || die "no fuzz target '$ONLY' (one of: ${TARGETS[*]})"
  TARGETS=("$ONLY")
fi

if ((BUILD_IT)); then
  command -v clang++ >/dev/null || die "clang++ not found (deploy/tacit setup installs it)"
  if [ ! -f "$BUILD/build.ninja" ]; then
    cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DCMAKE_CXX_COMPILER=clang++ -DTACIT_FUZZ=ON >/dev/null
  fi
  cmake --build "$BUILD" --target tacit_fuzzers -j "${TACIT_JOBS:-2}"
fi
((RUN_IT)) || exit 0

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
mkdir -p "$OUT/logs"
failed=0
for t in "${TARGETS[@]}"; do
  bin="$BUILD/fuzz/bin/$t"
  [ -x "$bin" ] || die "$bin is not built (run deploy/fuzz.sh without --no-build)"
  corpus="$OUT/corpus/$t" artifacts="$OUT/artifacts/$t/" log="$OUT/logs/$t.log"
  mkdir -p "$corpus" "$artifacts"
  dirs=("$corpus")
  [ -d "$ROOT/tests/fuzz/corpus/$t" ] && dirs+=("$ROOT/tests/fuzz/corpus/$t")
  [ -n "${SEEDS[$t]}" ] && dirs+=("${SEEDS[$t]}")
  dict=()
  [ -f "$ROOT/tests/fuzz/$t.dict" ] && dict=(-dict="$ROOT/tests/fuzz/$t.dict")
  status=0
  "$bin" -max_total_time="$SECONDS_PER_TARGET" -timeout="$TIMEOUT_S" \
    -rss_limit_mb="$RSS_LIMIT_MB" -malloc_limit_mb="$MALLOC_LIMIT_MB" -max_len=65536 \
    -artifact_prefix="$artifacts" -print_final_stats=1 "${dict[@]}" "${dirs[@]}" \
    >"$log" 2>&1 || status=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
  files=$(find "$corpus" -type f | wc -l)
  if [ "$status" -ne 0 ]; then
    failed=1
    what=$(grep -m1 -E '^==[0-9]+==ERROR|^SUMMARY|runtime error|ALARM|out-of-memory|deadly signal' "$log" || true)
    printf '%s: FOUND SOMETHING after %s runs (exit %d): %s\n  log: %s\n  input: %s\n' "$t" \
      "${runs:-?}" "$status" "${what:-see log}" "$log" "$(ls -t "$artifacts" | head -1)"
  else
    printf '%s: %s runs in %d s, corpus %d files, coverage %s edges, 0 crashes/hangs/ooms\n' \
      "$t" "${runs:-?}" "$SECONDS_PER_TARGET" "$files" "${cov:-?}"
  fi
done
exit "$failed"
