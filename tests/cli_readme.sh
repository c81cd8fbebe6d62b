#!/bin/sh
# The README's result tables are the pipeline's: the figure rules of
# scripts/figures.mk make the car-body band powers, the comfort summary and
# the steady-curving tables into a temporary FIGDIR, and
# scripts/readme_results.sh --check compares the README with them (the sweep
# table is checked in cli_sweep_full.sh, which has the sweeps).
. tests/cli_lib.sh
MAKE=${MAKE:-make}
F=$T/fig
want="$F/contact_table.md $F/train_yawdamp.tsv $F/carbody_bands.txt $F/comfort_summary.tsv $F/steady_case1-r2000.tsv $F/steady_case2-r5000.tsv $F/steady_case3-straight.tsv"
# shellcheck disable=SC2086
if env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL "$MAKE" -s --no-print-directory FIGDIR="$F" \
     SANITIZE="${SANITIZE:-}" $want > "$T/make.log" 2>&1; then
  ok "figure rules made the band, comfort and steady tables"
else
  notok "figure rules for the README tables: $(tail -n 3 "$T/make.log")"
fi
if sh scripts/readme_results.sh "$F" --check bands comfort steady fixes yawdamp benchseeds contact > "$T/drift" 2>&1; then
  ok "README band powers, comfort, steady-curving, before/after, train yaw-damper, seed timing and flexible-track flange-contact tables match the pipeline's outputs"
else
  notok "README result tables drifted: $(head -c 600 "$T/drift" | tr '\n' ' ')"
fi

# Case 3's sweeps on flexible track (issue #16): made in build/fig, or found
# current there (about 3 minutes of CPU when not), and the README's flexsweep
# table compared with them.  Not in a sanitizer build (the same code as
# tests/cli_sweep_flex.sh runs there, on shorter measurements).
if [ -n "${SANITIZE:-}" ]; then
  echo "skip - flexible-track sweeps in a sanitizer build (the normal build checks their drift)"
  exit 0
fi
G=build/fig
# shellcheck disable=SC2086
if env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL "$MAKE" -j2 -s --no-print-directory FIGDIR="$G" \
     SANITIZE="${SANITIZE:-}" "$G/sweep_case3-straight.tsv" "$G/flexsweep_ballasted.tsv" \
     "$G/flexsweep_slab.tsv" "$G/flexsweep_stiff.tsv" > "$T/make.log" 2>&1; then
  ok "figure rules ran Case 3's sweeps on rigid, stiffened, ballasted and slab track (or found them current in $G)"
else
  notok "flexible-track sweeps: $(tail -n 3 "$T/make.log" | tr '\n' ' ')"
fi
if sh scripts/readme_results.sh "$G" --check flexsweep > "$T/drift" 2>&1; then
  ok "README flexible-track sweep table matches the pipeline's outputs"
else
  notok "README flexible-track sweep table drifted: $(head -c 600 "$T/drift" | tr '\n' ' ')"
fi
