#!/usr/bin/env bash
# Measures issue 6's figures on hosts made of network namespaces (needs root): test 2's
# success rate over many real-time episodes on lossy links, how fast a killed teammate is
# noticed, how fast a restarted one rejoins, and how fast a robot with stale commands stops.
# Runs the multi-host tests with more episodes / repeats and collects their "figure:" lines.
#
#   deploy/multihost_eval.sh [--episodes N] [--repeats K] [--seed S] [--out FILE]
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD=${TACIT_BUILD_DIR:-"$ROOT/build"}
episodes=40 repeats=5 seed=21 out="$BUILD/multihost/figures.txt"
while [ $# -gt 0 ]; do
  case "$1" in
    --episodes) episodes=${2:?}; shift 2 ;;
    --repeats) repeats=${2:?}; shift 2 ;;
    --seed) seed=${2:?}; shift 2 ;;
    --out) out=${2:?}; shift 2 ;;
    *) echo "multihost_eval: unknown argument $1" >&2; exit 2 ;;
  esac
done
test_bin="$BUILD/bin/test_multihost"
[ -x "$test_bin" ] || { echo "multihost_eval: build first ($test_bin missing)" >&2; exit 2; }
mkdir -p "$(dirname "$out")"
: >"$out"
run() {  # run <gtest filter> [env...]
  local filter=$1
  shift
  env "$@" "$test_bin" --gtest_filter="$filter" 2>&1 | tee -a "$out.log" | grep '^figure:' | tee -a "$out" || true
}
echo "# $(date -u +%FT%TZ) episodes=$episodes repeats=$repeats seed=$seed" | tee -a "$out"
run 'LossyLinks.Test2KeepsPlaying*' TACIT_MULTIHOST_EPISODES="$episodes" TACIT_MULTIHOST_SEED="$seed"
for ((k = 0; k < repeats; k++)); do
  run 'Faults.AgentKilled*'
  run 'LossyLinks.StaleCommands*'
done
python3 - "$out" <<'PY'
import re, statistics, sys
text = open(sys.argv[1]).read()
for name in ("teammate_loss_noticed_ms", "rejoin_ms", "stale_stop_ms", "moves_again_ms"):
    v = [float(x) for x in re.findall(name + r"=([0-9.]+)", text)]
    if v:
        print(f"{name}: n={len(v)} median={statistics.median(v):.0f} max={max(v):.0f} all={v}")
PY
