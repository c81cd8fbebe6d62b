# Shared helpers of the tests/cli_*.sh scripts (sourced, not run).
# ok NAME / notok NAME print one TAP-like line each; expect_status checks the
# exit status of a command; the work folder is removed at exit.
BINDIR=${BINDIR:-bin}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
ok() { echo "ok - $*"; }
notok() { echo "not ok - $*"; }
check() { # check NAME COMMAND...: passes when COMMAND succeeds
  name=$1; shift
  if "$@" >/dev/null 2>&1; then ok "$name"; else notok "$name"; fi
}
# run CMD...: runs, keeps status in $rc, stdout in $T/out, stderr in $T/err
run() { "$@" >"$T/out" 2>"$T/err"; rc=$?; }
# expect_fail NAME STATUS PATTERN CMD...: exit STATUS, one stderr line matching PATTERN
expect_fail() {
  name=$1 want=$2 pat=$3; shift 3
  run "$@"
  if [ "$rc" -eq "$want" ] && grep -q -- "$pat" "$T/err"; then ok "$name"
  else notok "$name (status $rc, stderr: $(head -c 300 "$T/err"))"; fi
}
# expect_rejected NAME PATTERN CMD...: bad input as the toolkit promises it:
# exit status 2, exactly one stderr line matching PATTERN, and neither the
# output file $T/out.tsv nor a temporary of it (CMD gets "-o $T/out.tsv").
expect_rejected() {
  name=$1 pat=$2; shift 2
  rm -f "$T/out.tsv"
  "$@" -o "$T/out.tsv" >/dev/null 2>"$T/err"; rc=$?
  if [ "$rc" -eq 2 ] && [ ! -e "$T/out.tsv" ] && [ "$(wc -l <"$T/err")" -eq 1 ] &&
     grep -q -- "$pat" "$T/err" && ! ls "$T" | grep -q 'out\.tsv\.tmp'; then ok "$name"
  else notok "$name (status $rc, stderr: $(head -c 300 "$T/err"))"; fi
}

# flex_summary_ok COND STATS_RE: the last `run ... --summary --stats` of simulate on a flexible
# track wrote the seeds' Table-1 columns with 12 finite, non-negative values that meet the awk
# condition COND (on $1 .. $12), and a --stats line on stderr matching STATS_RE.
flex_summary_ok() {
  [ $rc -eq 0 ] &&
    [ "$(grep -v '^#' $T/out | head -1 | cut -f1,5,10,12)" = "$(printf 'lat_rail_disp_mm\tlat_wr_force_kN\tvert_body_acc\tsperling_vert')" ] &&
    grep -v '^#' $T/out | awk -F'\t' "NR == 2 { for (i = 1; i <= 12; i++) if (\$i != \$i + 0 || \$i < 0) bad++; exit bad || !($1) }" &&
    grep -q "$2" $T/err
}
