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
# Prints one line per target per seed (PASS/FAIL with the figures) and a summary; exit 1 if any FAIL.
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
node - "$DIR" "$SCENES" "${SEEDS[@]}" <<'JS'
const fs = require('fs');
const [dir, scenes, ...seeds] = process.argv.slice(2);
let fails = 0, total = 0;
const line = (ok, scene, seed, target, detail) => { total++; if (!ok) fails++; console.log(`${ok ? 'PASS' : 'FAIL'}  ${scene.padEnd(7)} seed ${String(seed).padEnd(5)} ${target.padEnd(34)} ${detail}`); };
for (const seed of seeds) for (const scene of scenes.split(/\s+/).filter(Boolean)) {
  const f = `${dir}/${scene}-${seed}.report.json`;
  let r;
  try { const s = fs.readFileSync(f, 'utf8'); r = JSON.parse(s.slice(s.indexOf('{'))); } catch { line(false, scene, seed, 'report', `missing or unreadable ${f}`); continue; }
  if (scene === 'busstop') {
    const cells = r.table1.cells.filter((c) => c.exposureS >= 30 && c.share !== null);
    const bad = cells.filter((c) => Math.abs(c.share - c.paperShare) > 0.05);
    const worst = cells.reduce((m, c) => Math.max(m, Math.abs(c.share - c.paperShare)), 0);
    line(bad.length === 0, scene, seed, 'Table 1 shares within 5 pp', `${cells.length - bad.length}/${cells.length} cells, worst ${(worst * 100).toFixed(1)} pp` + (bad.length ? `; off: ${bad.map((c) => `${c.zone}.${c.type} ${(c.share * 100).toFixed(1)}% vs ${(c.paperShare * 100).toFixed(0)}%`).join(', ')}` : ''));
    const md = cells.filter((c) => c.paperAvgS !== null && c.meanDurationS !== null);
    const badM = md.filter((c) => Math.abs(c.meanDurationRelDiff) > 0.15);
    const worstM = md.reduce((m, c) => Math.max(m, Math.abs(c.meanDurationRelDiff)), 0);
    line(badM.length === 0, scene, seed, 'Table 1 mean durations within 15%', `${md.length - badM.length}/${md.length} cells, worst ${(worstM * 100).toFixed(1)}%` + (badM.length ? `; off: ${badM.map((c) => `${c.zone}.${c.type} ${c.meanDurationS.toFixed(2)} s vs ${c.paperAvgS} s (n ${c.durationsCounted})`).join(', ')}` : ''));
    const s1 = r.study1;
    line(s1.holds === true, scene, seed, "Study 1's observations hold", s1.holds === null ? 'not computable (a glance style absent)' : s1.groups.short.windows.map((w, i) => { const l = s1.groups.long.windows[i]; return `w${i + 1} ${w.meanDurationS?.toFixed(1) ?? '-'}/${l.meanDurationS?.toFixed(1) ?? '-'} s ${w.meanDistinctPerMin?.toFixed(1) ?? '-'}/${l.meanDistinctPerMin?.toFixed(1) ?? '-'} per min`; }).join(', ') + ' (short/long)');
  } else {
    const t2 = r.table2;
    line(t2.tvd <= 0.03, scene, seed, 'Table 2 TVD <= 0.03', `TVD ${t2.tvd.toFixed(4)}`);
    const rows = t2.rows.filter((x) => x.paperAvgS !== null);
    const badM = rows.filter((x) => x.meanDurationRelDiff === null || Math.abs(x.meanDurationRelDiff) > 0.10);
    const worstM = rows.reduce((m, x) => Math.max(m, Math.abs(x.meanDurationRelDiff ?? 1)), 0);
    line(badM.length === 0, scene, seed, 'Table 2 mean durations within 10%', `${rows.length - badM.length}/${rows.length} rows, worst ${(worstM * 100).toFixed(1)}%` + (badM.length ? `; off: ${badM.map((x) => `${x.row} ${x.meanDurationS?.toFixed(3)} s vs ${x.paperAvgS} s`).join(', ')}` : ''));
    const out = t2.rows.filter((x) => x.outsidePaperRange > 0);
    line(out.length === 0, scene, seed, 'Table 2 no duration outside min-max', out.length ? out.map((x) => `${x.row}: ${x.outsidePaperRange}`).join(', ') : 'none outside');
  }
}
console.log(`\n${total - fails}/${total} targets pass${fails ? `; ${fails} FAIL` : ''}`);
process.exit(fails ? 1 : 0);
JS
