#!/usr/bin/env bash
# Held-out fidelity check of issue 7's targets on the current calibrated defaults.
# Run from the repository root:  npm run verify-fidelity -- [SEED ...]   (default seeds 101 202 303)
#   env: SCENES="busstop street" (default both), JOBS=2 (runs in parallel), KEEP=dir (keep reports there),
#        BUSSTOP_SECONDS=900 and STREET_SECONDS=600 (simulated seconds per run; the targets are stated for these),
#        CALIBRATE=1: first recalibrate, street then bus stop (the street's fit sets the watchfulness the
#        bus stop shares, so this order), with the commands below, and print their wall time.
# Bus stop (9 subjects, 900 s): every Table 1 cell with exposure >= 30 s within 5 pp of the paper's
#   share; every such cell's mean duration (paper average given) within 15% of the paper's.
#   Study 1's observations hold (the report's study1.holds: per quarter of the run, short-glancers' mean
#   duration below long-glancers', their distinct targets per minute above).
# Street (16 subjects, 600 s): Table 2 TVD <= 0.03; each row's mean duration within 10%;
#   no duration outside the paper's min-max (the report's outsidePaperRange count).
# Prints one line per target per seed (PASS/FAIL with the figures; src/cli/fidelity-verdicts.ts, the
#   targets of src/report/fidelity-targets.ts) and a summary; exit 1 if any FAIL.
set -u
SEEDS=("$@"); [ ${#SEEDS[@]} -eq 0 ] && SEEDS=(101 202 303)
SCENES=${SCENES:-"busstop street"}
JOBS=${JOBS:-2}
DIR=${KEEP:-$(mktemp -d /tmp/verify-fidelity.XXXXXX)}
mkdir -p "$DIR"
[ -f package.json ] && [ -d src/sim ] || { echo "run from the repository root" >&2; exit 2; }
if [ "${CALIBRATE:-0}" = 1 ]; then
  for cmd in "--scenario street --seconds 600 --seeds 24 --iterations 6 --start calibrated" \
             "--scenario busstop --seconds 900 --seeds 24 --iterations 6 --start calibrated"; do
    t0=$(date +%s)
    echo "npm run calibrate -- $cmd" >&2
    # shellcheck disable=SC2086
    npx tsx src/cli/calibrate.ts $cmd 2>&1 | tr '\r' '\n' | grep -E 'iteration|wrote' >&2 || { echo "calibration failed" >&2; exit 2; }
    echo "  took $(( $(date +%s) - t0 )) s wall" >&2
  done
fi
run_one() { # scene seed
  local scene=$1 seed=$2 secs=${BUSSTOP_SECONDS:-900} subj=9
  [ "$scene" = street ] && { secs=${STREET_SECONDS:-600}; subj=16; }
  local t="$DIR/$scene-$seed.json"
  if npx tsx src/cli/sim.ts --scenario "$scene" --seconds "$secs" --seed "$seed" --subjects "$subj" --out "$t" >/dev/null 2>"$DIR/$scene-$seed.err" \
    && npx tsx src/cli/report.ts "$t" --json >"$DIR/$scene-$seed.report.json" 2>>"$DIR/$scene-$seed.err"; then :; else echo "ERROR $scene seed $seed: see $DIR/$scene-$seed.err" >&2; fi
  rm -f "$t"
}
export -f run_one; export DIR
start=$(date +%s)
for seed in "${SEEDS[@]}"; do for scene in $SCENES; do echo "$scene $seed"; done; done | xargs -P "$JOBS" -n 2 bash -c 'run_one "$0" "$1"'
echo "runs took $(( $(date +%s) - start )) s wall (traces in $DIR)" >&2
npx tsx src/cli/fidelity-verdicts.ts "$DIR" "$SCENES" "${SEEDS[@]}"
