#!/usr/bin/env bash
# tools/plot-history on synthetic histories with known analytic signals:
#   CT = 0.3 + 0.5 cos(4 pi t/T), CL = 1.2 sin(2 pi t/T), tip_z_ratio = 3 cos(2 pi t/T - 30 deg),
#   40 steps per cycle, 2.5 cycles (averaging cycle t/T in [1, 2]).
# Checks the summary (mean CT 0.300 +- 1e-3, tip amplitude 3.0 +- 0.02, phase lag 30 +- 1 deg,
# unconverged steps, duplicate steps), the PNGs, a partial cycle, and the user errors (exit 2).
#   bash tests/tools/test_plot_history.sh [PROJECT_SOURCE_DIR]
set -uo pipefail
root=${1:-$(cd "$(dirname "$0")/../.." && pwd)}
tool="$root/tools/plot-history"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0
check() {  # check DESCRIPTION CONDITION-COMMAND...
  local what=$1; shift
  if "$@"; then echo "ok   $what"; else echo "FAIL $what"; fails=$((fails + 1)); fi
}

header="step,time_s,t_over_T,CL,CT,CFx,CFy,CFz,CMx,CMy,CMz,tip_z_ratio,tip_twist_deg,subiterations,pseudo_iterations,interface_residual,fluid_drop_decades,converged,wall_time_s"
# write_history FILE NSTEPS [DROP_COLUMN]: steps 1..NSTEPS at t/T = step/40 (f = 0.5 Hz);
# step 50 is written twice (a first, wrong row then the right one); steps 30 and 70 hit the
# sub-iteration cap (converged 0, 10 sub-iterations), the others take 4.
write_history() {
  awk -v n="$2" -v drop="${3:-}" -v header="$header" 'BEGIN {
    OFS = ","; pi = atan2(0, -1); f = 0.5
    nc = split(header, cols, ",")
    line = ""
    for (c = 1; c <= nc; c++) if (cols[c] != drop) line = line (line == "" ? "" : ",") cols[c]
    print line
    for (s = 1; s <= n; s++) {
      if (s == 50) row(s, 1)
      row(s, 0)
    }
  }
  function row(s, wrong,   tt, v, c, line) {
    tt = s / 40.0
    v["step"] = s; v["time_s"] = tt / f; v["t_over_T"] = tt
    v["CT"] = wrong ? 99 : 0.3 + 0.5 * cos(4 * pi * tt)
    v["CL"] = 1.2 * sin(2 * pi * tt)
    v["tip_z_ratio"] = wrong ? -99 : 3 * cos(2 * pi * tt - 30 * pi / 180)
    v["CFx"] = -v["CT"]; v["CFy"] = 0; v["CFz"] = v["CL"]; v["CMx"] = 0; v["CMy"] = 0; v["CMz"] = 0
    v["tip_twist_deg"] = 2 * sin(2 * pi * tt)
    v["subiterations"] = (s == 30 || s == 70) ? 10 : 4
    v["converged"] = (s == 30 || s == 70) ? 0 : 1
    v["pseudo_iterations"] = 30; v["interface_residual"] = 1e-7; v["fluid_drop_decades"] = 3
    v["wall_time_s"] = 2.0 * s
    line = ""
    for (c = 1; c <= nc; c++)
      if (cols[c] != drop) line = line (line == "" ? "" : ",") sprintf("%.10g", v[cols[c]])
    print line
  }' > "$1"
}
# col FILE COLUMN [ROW]: value of COLUMN (by header name) in data row ROW (default 1) of a CSV
col() {
  awk -F, -v name="$2" -v want="${3:-1}" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == name) c = i; next }
    NR - 1 == want { print $c }' "$1"
}
near() {  # near VALUE EXPECTED TOL
  awk -v v="$1" -v e="$2" -v t="$3" 'BEGIN { exit !(v != "" && (v - e) <= t && (e - v) <= t) }'
}
nonempty() { [[ -s "$1" ]]; }

# ---- full run: 2.5 cycles --------------------------------------------------------------------
write_history "$tmp/flex.csv" 100
/usr/bin/python3 "$tool" "$tmp/flex.csv" -o "$tmp/out" --label flexible > "$tmp/stdout" 2> "$tmp/stderr"
rc=$?
cat "$tmp/stdout"
check "exit code 0 (got $rc)" test "$rc" -eq 0
s="$tmp/out.summary.csv"
check "summary csv written" nonempty "$s"
echo "  summary: cycle [$(col "$s" cycle_start_t_over_T), $(col "$s" cycle_end_t_over_T)]" \
     "mean_CT=$(col "$s" mean_CT) tip=$(col "$s" tip_amplitude_ratio)" \
     "lag=$(col "$s" tip_phase_lag_deg) sub=$(col "$s" mean_subiterations)" \
     "unconverged=$(col "$s" unconverged_steps) steps=$(col "$s" steps) wall=$(col "$s" cycle_wall_time_s)"
check "averaging cycle t/T in [1, 2]" near "$(col "$s" cycle_start_t_over_T)" 1 1e-9
check "full cycle flagged" test "$(col "$s" full_cycle)" = 1
check "40 steps in the cycle" test "$(col "$s" steps)" = 40
check "mean CT 0.300 +- 1e-3" near "$(col "$s" mean_CT)" 0.300 1e-3
check "tip amplitude 3.0 +- 0.02" near "$(col "$s" tip_amplitude_ratio)" 3.0 0.02
check "tip peak to peak 6.0 +- 0.04" near "$(col "$s" tip_peak_to_peak_ratio)" 6.0 0.04
check "peak to peak compared with 3.284" grep -q 'vs experiment 3.284' "$tmp/stdout"
check "phase lag 30 +- 1 deg" near "$(col "$s" tip_phase_lag_deg)" 30 1
check "mean CL 0 +- 1e-3" near "$(col "$s" mean_CL)" 0 1e-3
check "1 unconverged step in the cycle (step 70; 30 is outside)" test "$(col "$s" unconverged_steps)" = 1
check "mean sub-iterations (39*4+10)/40" near "$(col "$s" mean_subiterations)" 4.15 1e-9
check "wall time of the cycle 80 s" near "$(col "$s" cycle_wall_time_s)" 80 1e-9
check "relative CT difference vs 0.320" near "$(col "$s" CT_rel_diff)" -0.0625 3e-3
check "table prints mean CT" grep -Eq '^mean CT +0\.300[0-9]' "$tmp/stdout"
check "table compares with the experiment" grep -q 'vs experiment 0.320' "$tmp/stdout"
for q in CT CL tip; do
  check "PNG $q exists and is non-empty" nonempty "$tmp/out.$q.png"
  check "PNG $q is a PNG" bash -c "head -c 8 '$tmp/out.$q.png' | grep -q PNG"
done

# ---- two histories overlaid, no reference, default labels --------------------------------------
write_history "$tmp/rigid.csv" 100
/usr/bin/python3 "$tool" "$tmp/flex.csv" "$tmp/rigid.csv" --reference none -o "$tmp/two" > "$tmp/stdout2" 2>&1
rc=$?
check "two histories: exit 0 (got $rc)" test "$rc" -eq 0
check "two histories: 2 summary rows" test "$(col "$tmp/two.summary.csv" label 2)" = rigid.csv
check "two histories: tip PNG" nonempty "$tmp/two.tip.png"
check "reference none: no comparison" bash -c "! grep -q 'vs experiment' '$tmp/stdout2'"

# ---- partial cycle ----------------------------------------------------------------------------
write_history "$tmp/short.csv" 24
/usr/bin/python3 "$tool" "$tmp/short.csv" -o "$tmp/short" > "$tmp/stdout3" 2>&1
rc=$?
check "partial cycle: exit 0 (got $rc)" test "$rc" -eq 0
check "partial cycle: said so" grep -q 'PARTIAL' "$tmp/stdout3"
check "partial cycle: full_cycle 0" test "$(col "$tmp/short.summary.csv" full_cycle)" = 0
check "partial cycle: PNG" nonempty "$tmp/short.CT.png"

# ---- user errors: exit 2, a message naming the file and the column, no traceback ---------------
write_history "$tmp/nocol.csv" 100 tip_z_ratio
/usr/bin/python3 "$tool" "$tmp/nocol.csv" -o "$tmp/nocol" > /dev/null 2> "$tmp/err"
rc=$?
echo "  missing column message: $(cat "$tmp/err")" | cut -c1-160
check "missing column: exit 2 (got $rc)" test "$rc" -eq 2
check "missing column: names the column" grep -q tip_z_ratio "$tmp/err"
check "missing column: names the file" grep -q nocol.csv "$tmp/err"
check "missing column: no traceback" bash -c "! grep -q Traceback '$tmp/err'"
/usr/bin/python3 "$tool" "$tmp/does-not-exist.csv" -o "$tmp/x" > /dev/null 2> "$tmp/err"
rc=$?
echo "  missing file message: $(cat "$tmp/err")"
check "missing file: exit 2 (got $rc)" test "$rc" -eq 2
check "missing file: names the file" grep -q does-not-exist.csv "$tmp/err"
check "missing file: no traceback" bash -c "! grep -q Traceback '$tmp/err'"

if ((fails)); then echo "$fails check(s) failed"; exit 1; fi
echo "all checks passed"
