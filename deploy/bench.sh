#!/usr/bin/env bash
# Runs every benchmark and writes one figure a line to <build>/bench/figures.jsonl:
# {"name": ..., "value": ..., "unit": ...}. Called by `deploy/tacit bench`.
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD=${1:-"$ROOT/build"}
OUT="$BUILD/bench"
RAW="$OUT/raw"
mkdir -p "$RAW"
FIGURES="$OUT/figures.jsonl"
: >"$FIGURES.tmp"

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
for bench in "$OUT"/bin/bench_*; do
  [ -x "$bench" ] || continue
  name=$(basename "$bench")
  echo "== $name"
  "$bench" --benchmark_out="$RAW/$name.json" --benchmark_out_format=json
  python3 "$ROOT/deploy/bench/collect.py" "$RAW/$name.json" >>"$FIGURES.tmp"
done

# Whole-system figures: the lockstep sim with one agent process per robot over DDS.
# test2.yaml has camera sensing (the sim renders, the agents perceive); test2_detections.yaml
# the same game on ready-made detections (the fast option).
echo "== lockstep run: sim + 3 agent processes"
export TACIT_DOMAIN_ID=${TACIT_DOMAIN_ID:-231}
"$ROOT/deploy/tacit" launch "$ROOT/deploy/scenarios/test2.yaml" --episodes 10 --seed 1 \
  --report "$RAW/lockstep_run.json" --log-level warn
"$ROOT/deploy/tacit" launch "$ROOT/deploy/scenarios/test2_detections.yaml" --episodes 10 \
  --seed 1 --report "$RAW/lockstep_detections.json" --log-level warn
python3 - "$RAW/lockstep_detections.json" >>"$FIGURES.tmp" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
print(json.dumps({"name": "sim.detections.lockstep_realtime_factor", "value": r["realtime_factor"],
                  "unit": "x", "source": "test2_detections lockstep, %d episodes, %.0f s simulated in %.1f s"
                  % (r["episodes"], r["sim_seconds"], r["wall_seconds"])}))
PY
# The same episodes again, the sim also scoring the agents' estimates against the truth.
"$ROOT/deploy/tacit" launch "$ROOT/deploy/scenarios/test2.yaml" --episodes 10 --seed 1 \
  --report "$RAW/lockstep_scored.json" --score-localisation --log-level warn
python3 - "$RAW/lockstep_run.json" "$RAW/lockstep_scored.json" >>"$FIGURES.tmp" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
print(json.dumps({"name": "sim.lockstep_realtime_factor", "value": r["realtime_factor"],
                  "unit": "x", "source": "test2 (camera sensing) lockstep, %d episodes, %.0f s simulated in %.1f s"
                  % (r["episodes"], r["sim_seconds"], r["wall_seconds"])}))
# Localisation as the whole system sees it: the agents' shared estimates against the
# sim's truth, robots interacting (occlusion, pushing) -- harder than the filter bench.
r = json.load(open(sys.argv[2]))
for key, name, unit in (("pose_error_cm_mean", "system.pose_error_cm_mean", "cm"),
                        ("heading_error_deg_mean", "system.heading_error_deg_mean", "deg")):
    print(json.dumps({"name": name, "value": r[key], "unit": unit,
                      "source": "test2 lockstep, %d pose samples" % r["pose_samples"]}))
PY

# The whole evaluation (deploy/tacit eval): sim + agents + the eval participant.
echo "== eval: test2, 30 episodes"
"$ROOT/deploy/tacit" eval "$ROOT/deploy/scenarios/test2.yaml" --episodes 30 --seed 1 \
  --out "$RAW/eval_test2" | tail -1
python3 - "$RAW/eval_test2/report.json" >>"$FIGURES.tmp" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
print(json.dumps({"name": "eval.realtime_factor", "value": r["realtime_factor"], "unit": "x",
                  "source": "deploy/tacit eval test2, %d episodes, %.0f s simulated in %.1f s"
                  % (r["episodes"], r["sim_seconds"], r["wall_seconds"])}))
PY

# The same evaluation on the sim's ready-made detections (the fast option, no camera).
echo "== eval: test2_detections, 30 episodes"
"$ROOT/deploy/tacit" eval "$ROOT/deploy/scenarios/test2_detections.yaml" --episodes 30 --seed 1 \
  --out "$RAW/eval_test2_detections" | tail -1
python3 - "$RAW/eval_test2_detections/report.json" >>"$FIGURES.tmp" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
print(json.dumps({"name": "eval.detections.realtime_factor", "value": r["realtime_factor"],
                  "unit": "x", "source": "deploy/tacit eval test2_detections, %d episodes, %.0f s "
                  "simulated in %.1f s" % (r["episodes"], r["sim_seconds"], r["wall_seconds"])}))
PY

# The shipped case-bases (deploy/tacit train): counts at each stage, from their headers.
python3 - "$ROOT/deploy/casebases" >>"$FIGURES.tmp" <<'PY'
import json, os, re, sys
folder = sys.argv[1]
for name in sorted(os.listdir(folder)):
    if not name.endswith(".csv"):
        continue
    behavior = name[:-4]
    counts, cases = {}, 0
    with open(os.path.join(folder, name)) as f:
        for line in f:
            if line.startswith("# counts:"):
                counts = dict(kv.split("=") for kv in line[len("# counts:"):].split())
            elif line and line[0].isdigit():
                cases += 1
    for stage in ("raw", "clustered", "conflicts"):
        if stage in counts:
            print(json.dumps({"name": "casebase.%s.%s" % (behavior, stage),
                              "value": int(counts[stage]), "unit": "cases",
                              "source": "deploy/casebases/" + name}))
    print(json.dumps({"name": "casebase.%s.shipped" % behavior, "value": cases,
                      "unit": "cases", "source": "after review, deploy/casebases/" + name}))
PY

# Fault-tolerance timings (issue 6 targets: a lost teammate noticed <= 300 ms, stale commands
# stop a robot within 300 ms, a restarted agent rejoins <= 2 s): the multi-host fault tests,
# in their network namespaces, repeated; each run prints "figure: name=value" lines.
if [ -x "$BUILD/bin/test_multihost" ] && [ "$(id -u)" = 0 ]; then
  echo "== fault timings: multi-host fault tests, 5 runs"
  "$BUILD/bin/test_multihost" --gtest_repeat=5 \
    --gtest_filter='Faults.AgentKilled*:LossyLinks.StaleCommands*' >"$RAW/faults.log" 2>&1 || true
  python3 - "$RAW/faults.log" >>"$FIGURES.tmp" <<'PY'
import json, re, statistics, sys
values = {}
for line in open(sys.argv[1], errors="replace"):
    m = re.match(r"figure: (teammate_loss_noticed_ms|rejoin_ms|stale_stop_ms)=(\d+)", line)
    if m:
        values.setdefault(m.group(1), []).append(int(m.group(2)))
for name, v in sorted(values.items()):
    for stat, x in (("median", statistics.median(v)), ("max", max(v))):
        print(json.dumps({"name": "fault.%s.%s" % (name, stat), "value": x, "unit": "ms",
                          "source": "test_multihost, %d runs: %s" % (len(v), v)}))
PY
fi

mv "$FIGURES.tmp" "$FIGURES"
echo "== figures ($FIGURES)"
cat "$FIGURES"
