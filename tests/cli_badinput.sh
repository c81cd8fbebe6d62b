#!/bin/sh
# Every program in bin/ against every class of bad input that applies to it:
# exit status 2, exactly one line "PROG: FILE:LINE: message" (or naming the
# option) on stderr, and no output file (nor temporary) left behind.
#
# The table below has one row per case: PROG|CLASS|ARGS|PATTERN.
#   PROG     a program name, or * for every program with an entry in
#            tests/hardening_table.sh (the parameter layer they all share)
#   ARGS     its arguments; a leading + puts the program's quick-run
#            arguments (hardening_table.sh) first, so only this fault is wrong
#   PATTERN  extended regex that must follow "PROG: " on the message line
# @ stands for the work folder in ARGS and PATTERN.  Rows of a program not
# built yet are reported as skipped and run as soon as it lands.
. tests/cli_lib.sh
. tests/hardening_table.sh
prog_setup "$T"

# ---- bad files -----------------------------------------------------------------
w() { printf '%b' "$2" > "$T/$1"; }
w sec.ini    '[wheelset]\nmass = 1650\n[nosuch]\nk = 2\n'
w key.ini    '[bogie]\nmas = 2000\n'
w dup.ini    '[bogie]\nmass = 2000\nmass = 2100\n'
w num.ini    '[bogie]\nmass = 2,5e3\n'
w unit.ini   '[bogie]\nmass = 2000 kg\n'
w nan.ini    '[bogie]\nmass = nan\n'
w big.ini    '[bogie]\nmass = 1e400\n'
w tiny.ini   '[bogie]\nmass = 1e-400\n'
w negm.ini   '# a comment\n[wheelset]\nmass = -1650\n'
w negk.ini   '[primary]\nky = -1e6\n'
w negv.ini   '[run]\nspeed_kmh = -200\n'
w empty.ini  '[bogie]\nmass =\n'
w nosec.ini  'mass = 2000\n'
w cont.ini   '[bogie]\nmass = 2000\n  2100\n'
w cr.ini     '[bogie]\rmass = 2000\r'
w nul.ini    '[bogie]\nmass = 20\00000\n'
w hdr.ini    '[bogie\nmass = 2000\n'
w words.ini  '[bogie]\nmass 2000\n'
w capsec.ini '[Track]\nradius = 3000\n'
w othersec.ini '[track]\nspeed_kmh = 200\n'
w typo.ini   '[track]\nraduis = 3000\n'
awk 'BEGIN { printf "[bogie]\nmass = 2"; for (i = 0; i < 300; i++) printf "0"; print "" }' > "$T/long.ini"
# tables
w t_empty.tsv   '# nothing but comments\n\n'
w t_hdr.tsv     '# header, no rows\ntime_s\ty_m\tacc_y\n'
w t_cell.tsv    'time_s\ty_m\tacc_y\n0\t0\t0\n0.01\tabc\t0\n'
w t_nan.tsv     'time_s\ty_m\tacc_y\n0\t0\t0\n0.01\tnan\t0\n'
w t_fields.tsv  'time_s\ty_m\tacc_y\n0\t0\t0\n0.01\t0\n'
w t_nul.tsv     'time_s\ty_m\tacc_y\n0\t0\t0\n0.01\t0\000\t0\n'
awk 'BEGIN { print "time_s\ty_m\tacc_y"; for (i = 0; i < 1000; i++) printf "%.4f\t0\t0\n", (i < 500 ? i : i + 0.5) / 100 }' > "$T/t_gap.tsv"
awk 'BEGIN { print "time_s\ty_m\tacc_y"; for (i = 0; i < 1000; i++) printf "%.4f\t0\t0\n", (i == 600 ? 5.9 : i / 100) }' > "$T/t_back.tsv"
# two-column irregularity tables (s, w)
w x_few.txt    's\tw\n0\t0\n1\t0.001\n'
w x_back.txt   's\tw\n0\t0\n1\t0.001\n0.5\t0\n2\t0\n'
w x_cell.txt   's\tw\n0\t0\n1\tone\n2\t0\n'
w x_three.txt  '0 0\n1 0.001 5\n2 0\n'
w x_nul.txt    's\tw\n0\t0\n1\t0.001\n2\t0\000\n3\t0\n'
# profiles (lateral mm, height mm)
w p_few.txt    '-70 -9\n-60 -10\n-50 -11\n'
w p_back.txt   '-70 -9\n-60 -10\n-50 -11\n-55 -12\n-40 -13\n-30 -14\n-20 -15\n-10 -16\n0 -17\n'
w p_cell.txt   '-70 -9\n-60 -10\n-50 x\n-40 -13\n-30 -14\n-20 -15\n-10 -16\n0 -17\n'
w p_inf.txt    '-70 -9\n-60 -10\n-50 inf\n-40 -13\n-30 -14\n-20 -15\n-10 -16\n0 -17\n'
w p_nul.txt    '-70 -9\n-60 -10\000\n-50 -11\n-40 -13\n-30 -14\n-20 -15\n-10 -16\n0 -17\n'
mkdir -p "$T/adir"
w prof.ini "[contact]\nwheel_profile = $T/p_back.txt\n"
w ezone.ini   '[structure]\ntype = slab\nlength = 48\n\nend_zone = 24\n'

table() {
cat <<'EOF'
*|unknown section|+ -p @/sec.ini|@/sec.ini:3: unknown section \[nosuch\]
*|unknown key|+ -p @/key.ini|@/key.ini:2: unknown key 'mas' in section \[bogie\]
*|duplicate key|+ -p @/dup.ini|@/dup.ini:3: duplicate key bogie.mass
*|malformed number|+ -p @/num.ini|@/num.ini:2: bogie.mass: '2,5e3' is not a number
*|number with a unit|+ -p @/unit.ini|@/unit.ini:2: bogie.mass: '2000 kg' is not a number
*|NaN|+ -p @/nan.ini|@/nan.ini:2: bogie.mass: 'nan' is not a finite number
*|overflowing number|+ -p @/big.ini|@/big.ini:2: bogie.mass: '1e400' is not a finite number
*|underflowing number|+ -p @/tiny.ini|@/tiny.ini:2: bogie.mass: '1e-400' is too small
*|negative mass|+ -p @/negm.ini|@/negm.ini:3: wheelset.mass = -1650 is outside its valid range
*|negative stiffness|+ -p @/negk.ini|@/negk.ini:2: primary.ky = -1e\+06 is outside its valid range
*|negative speed|+ -p @/negv.ini|@/negv.ini:2: run.speed_kmh = -200 is outside its valid range
*|zero speed|+ -s run.speed_kmh=0|--set run.speed_kmh: run.speed_kmh = 0 is outside its valid range
*|infinite speed|+ -s run.speed_kmh=inf|--set run.speed_kmh: run.speed_kmh: 'inf' is not a finite number
*|zero damping of a Maxwell yaw damper|+ -s yaw_damper.c=0|--set yaw_damper.c: yaw_damper.c = 0 is outside its valid range
*|negative flange gap|+ -s contact.flange_gap=-0.001|--set contact.flange_gap: contact.flange_gap = -0.001 is outside
*|non-integer count|+ -s sweep.periods=2.5|--set sweep.periods: sweep.periods = 2.5 must be an integer
*|unknown choice|+ -s irregularity.type=cosine|--set irregularity.type: irregularity.type: 'cosine' is not one of
*|empty text value|+ -s irregularity.file=|--set irregularity.file: irregularity.file: empty value
*|empty value|+ -p @/empty.ini|@/empty.ini:2: bogie.mass: '' is not a number
*|key before any section|+ -p @/nosec.ini|@/nosec.ini:1: key 'mass' before any \[section\]
*|indented continuation line|+ -p @/cont.ini|@/cont.ini:3: indented line taken as the continuation of 'mass'
*|CR-only line ends|+ -p @/cr.ini|@/cr.ini:1: unexpected text after the section header \[bogie\]
*|NUL byte|+ -p @/nul.ini|@/nul.ini:2: NUL byte
*|unclosed section header|+ -p @/hdr.ini|@/hdr.ini:1: not a 'key = value' line
*|line without =|+ -p @/words.ini|@/words.ini:2: not a 'key = value' line
*|too long line|+ -p @/long.ini|@/long.ini:2: line longer than
*|binary file|+ -p /dev/urandom|/dev/urandom:[0-9]+: 
*|missing parameter file|+ -p @/none.ini|@/none.ini: cannot open parameter file: No such file
*|directory as parameter file|+ -p @/adir|@/adir: cannot read parameter file: Is a directory
*|--set unknown key|+ -s bogie.nosuch=1|--set bogie.nosuch: unknown key
*|--set without =|+ -s bogie.mass|--set bogie.mass: expected KEY=VALUE
*|unknown option|+ --nosuch|unknown option '--nosuch'
*|stray argument|+ stray|unexpected argument 'stray'
*|option without its value|+ -p|option '-p' needs a value
linbogie|fmin >= fmax|+ --fmin 5 --fmax 1|--fmin/--fmax: need 0 < fmin < fmax
linbogie|non-finite fmin|+ --fmin nan|--fmin: 'nan' is not a finite number
linbogie|empty frequency list|+ --freqs ,|--freqs: '' is not a finite number
linbogie|empty list element|+ --freqs 1,,2|--freqs: '' is not a finite number
linbogie|negative frequency|+ --freqs 1,-2|--freqs: -2 is not a frequency
linbogie|zero count|+ --nf 0|--nf: '0' is not an integer in
linbogie|non-integer count|+ --nf 2.5|--nf: '2.5' is not an integer in
linbogie|unknown output state|+ --output y9|--output: 'y9' is not one of
linbogie|vmin >= vmax|--critical-speed --vmin 300 --vmax 100|--vmin/--vmax: need 0 < vmin < vmax
sweep|empty list element|+ --freqs 1,,2|--freqs: '' is not a finite number
sweep|zero frequency|--model bogie --freqs 0|--freqs: 
*|negative amplitude|+ -s irregularity.amplitude_pp=-0.001|--set irregularity.amplitude_pp: irregularity.amplitude_pp = -0.001 is outside
sweep|zero tolerance|+ -s sweep.tolerance=0|--set sweep.tolerance: sweep.tolerance = 0 is outside
sweep|unknown model|--model nosuch --freqs 1|--model: 
sweep|history folder missing|+ --save-histories @/nodir --history-freqs 2|--save-histories @/nodir: not a directory
trackgeom|radius of a few metres|+ -s track.radius=2|--set track.radius: track.radius: .R. = 2 m is below
trackgeom|zero step|--ds 0|--ds: need a step > 0
trackgeom|missing irregularity file|+ -s irregularity.type=file -s irregularity.file=@/none.txt|--set irregularity.file: irregularity.file: cannot read '@/none.txt': No such file
trackgeom|directory as irregularity file|+ -s irregularity.type=file -s irregularity.file=@/adir|--set irregularity.file: irregularity.file: @/adir: is a directory
trackgeom|device as irregularity file|+ -s irregularity.type=file -s irregularity.file=/dev/zero|--set irregularity.file: irregularity.file: /dev/zero: is a device
trackgeom|irregularity with too few points|+ -s irregularity.type=file -s irregularity.file=@/x_few.txt|(--set irregularity.file: irregularity.file: )?@/x_few.txt: 2 data rows, at least 3
trackgeom|non-monotonic irregularity|+ -s irregularity.type=file -s irregularity.file=@/x_back.txt|(--set irregularity.file: irregularity.file: )?@/x_back.txt:4: first column 0.5 does not increase
trackgeom|non-numeric irregularity|+ -s irregularity.type=file -s irregularity.file=@/x_cell.txt|(--set irregularity.file: irregularity.file: )?@/x_cell.txt:3: 'one' is not a finite number
trackgeom|three-column irregularity|+ -s irregularity.type=file -s irregularity.file=@/x_three.txt|(--set irregularity.file: irregularity.file: )?@/x_three.txt:2: expected 2 columns
trackgeom|NUL in irregularity file|+ -s irregularity.type=file -s irregularity.file=@/x_nul.txt|(--set irregularity.file: irregularity.file: )?@/x_nul.txt:4: NUL byte
simulate|end zones covering the structure|-p @/ezone.ini --summary|@/ezone.ini:5: structure.end_zone: 2 x 24 m leaves nothing of the structure \(length 48 m\)
trackdyn|no analysis|-p data/tracks/ballasted-zhai2004.ini|need one of --static, --receptance
trackdyn|rigid structure|--static --load x=1,P=1|default: structure.type: rigid track has no structure
trackdyn|two analyses|+ --modes|--static, --receptance, --moving-load, --modes and --accuracy exclude each other
trackdyn|load without x|+ --load P=1|--load: 'P=1' has no x=
trackdyn|unknown load key|+ --load x=1,Q=2|--load: unknown key 'Q'
trackdyn|load not a number|+ --load x=1,P=7kN|--load: '7kN' is not a finite number
trackdyn|load off the track|+ --load x=100,P=1|--load: x = 100 m is off the track
trackdyn|moving load without loads|-p data/tracks/ballasted-zhai2004.ini --moving-load|--moving-load needs at least one --load
trackdyn|receptance point off the track|-p data/tracks/ballasted-zhai2004.ini --receptance --transfer 100 --nf 2|--transfer: response point 130 m is off the track
trackdyn|odd elements on slab|-p data/tracks/slab-crts1.ini -s structure.elements_per_span=3 --modes|--set structure.elements_per_span: structure.elements_per_span: slab track needs an even number
trackdyn|length not whole spans|+ -s structure.length=10.1|--set structure.length: structure.length: 10.1 m is not a whole number
trackdyn|zero frequency|-p data/tracks/ballasted-zhai2004.ini --receptance --fmin 0|--fmin: need a frequency > 0
psd|missing input|-i @/none.tsv --time time_s --column y_m|@/none.tsv: No such file
psd|directory as input|-i @/adir --time time_s --column y_m|@/adir: is a directory
psd|device as input|-i /dev/zero --time time_s --column y_m|/dev/zero: is a device
psd|empty table|-i @/t_empty.tsv --time time_s --column y_m|@/t_empty.tsv: no header line
psd|no data rows|-i @/t_hdr.tsv --time time_s --column y_m|@/t_hdr.tsv: no data rows
psd|missing column|-i @/record.tsv --time time_s --column nosuch|@/record.tsv:2: no column 'nosuch'
psd|missing time column|-i @/record.tsv --column y_m|@/record.tsv:2: no column 't'
psd|non-numeric cell|-i @/t_cell.tsv --time time_s --column y_m|@/t_cell.tsv:3: column 'y_m': 'abc' is not a finite number
psd|NaN cell|-i @/t_nan.tsv --time time_s --column y_m|@/t_nan.tsv:3: column 'y_m': 'nan' is not a finite number
psd|missing field|-i @/t_fields.tsv --time time_s --column y_m|@/t_fields.tsv:3: 2 fields, the header
psd|NUL in table|-i @/t_nul.tsv --time time_s --column y_m|@/t_nul.tsv:3: NUL byte
psd|non-uniform time column|-i @/t_gap.tsv --time time_s --column y_m --segment 2|@/t_gap.tsv:[0-9]+: column 'time_s' is not uniformly sampled
psd|time going back|-i @/t_back.tsv --time time_s --column y_m --segment 2|@/t_back.tsv:[0-9]+: column 'time_s' does not increase
psd|zero segment|+ --segment 0|--segment: 
psd|overlap of 1|+ --overlap 1|--overlap: 
psd|unknown window|+ --window foo|--window: 
psd|decreasing bands|+ --bands 5,1|--bands: 
psd|bands beyond Nyquist|+ --bands 1,80|--bands: 
comfort|missing input|-i @/none.tsv --time time_s --lateral acc_y|@/none.tsv: No such file
comfort|empty table|-i @/t_empty.tsv --time time_s --lateral acc_y|@/t_empty.tsv: no header line
comfort|missing column|-i @/record.tsv --time time_s --lateral nosuch|@/record.tsv:2: no column 'nosuch'
comfort|non-numeric cell|-i @/t_cell.tsv --time time_s --lateral y_m|@/t_cell.tsv:3: column 'y_m': 'abc' is not a finite number
comfort|non-uniform time column|-i @/t_gap.tsv --time time_s --lateral acc_y|@/t_gap.tsv:[0-9]+: column 'time_s' is not uniformly sampled
comfort|unknown weighting|--weighting Wx --freqs 1|--weighting: 
comfort|zero frequency|--weighting Wd --freqs 0,1|--freqs: 
contact|missing profile|--wheel @/none.txt|--wheel: @/none.txt: cannot open
contact|directory as profile|--wheel @/adir|(--wheel|--set contact.wheel_profile): @/adir: is a directory
contact|device as profile|--wheel /dev/zero|(--wheel|--set contact.wheel_profile): /dev/zero: is a device
contact|profile with too few points|--wheel @/p_few.txt|@/p_few.txt:[0-9]+: 3 points, a profile needs at least
contact|non-monotonic profile|--wheel @/p_back.txt|@/p_back.txt:4: lateral coordinate -55 mm does not increase
contact|non-numeric profile|--rail @/p_cell.txt|@/p_cell.txt:3: expected two numbers
contact|non-finite profile|--wheel @/p_inf.txt|@/p_inf.txt:3: not a finite number
contact|NUL in profile|--wheel @/p_nul.txt|@/p_nul.txt:[0-9]+: 
psd|a parameter file (psd reads none)|+ -p @/key.ini|-p: psd reads no parameters
comfort|a parameter setting (comfort reads none)|+ -s bogie.mass=1|-s: comfort reads no parameters
trackgeom|--set of a section it does not read|+ -s bogie.mass=2000|--set bogie.mass: trackgeom does not read \[bogie\]
*|misspelt key, with a suggestion|+ -s track.raduis=3|--set track.raduis: unknown key \(did you mean track.radius\?\)
*|section in capitals, with a suggestion|+ -p @/capsec.ini|@/capsec.ini:1: unknown section \[Track\] \(did you mean \[track\]\?\)
*|key of another section, with a suggestion|+ -p @/othersec.ini|@/othersec.ini:2: unknown key 'speed_kmh' in section \[track\] \(did you mean run.speed_kmh\?\)
*|misspelt key in a file, with a suggestion|+ -p @/typo.ini|@/typo.ini:2: unknown key 'raduis' in section \[track\] \(did you mean 'radius'\?\)
*|misspelt option and its value: one line|+ --frequencies 1|unknown option '--frequencies'
contact|bad profile from a parameter file|-p @/prof.ini|(@/prof.ini:2: .*)?@/p_back.txt:4: lateral coordinate
contact|unknown built-in profile|-s contact.wheel_profile=nosuch|--set contact.wheel_profile: no built-in profile 'nosuch'
EOF
}

# ---- the run -----------------------------------------------------------------
progs=$(prog_list)
# The parameter-layer rows (*) are for the programs that read parameters
# (psd and comfort read none and have no -p, -s).
pprogs=$(for p in $progs; do "$BINDIR/$p" --help | grep -q -- '--params FILE' && echo "$p"; done)
has() { echo "$progs" | grep -qx "$1"; }
O=$T/out
mkdir -p "$O"
table | while IFS='|' read -r p class args pat; do
  if [ "$p" = '*' ]; then
    targets=$pprogs
  elif has "$p"; then
    targets=$p
  else
    ok "$p: $class # SKIP $p not built"
    continue
  fi
  for prog in $targets; do
    a=$(echo "$args" | sed "s|@|$T|g")
    re=$(echo "$pat" | sed "s|@|$T|g")
    case $a in
      +*)
        if ! quick=$(prog_quick "$prog"); then
          ok "$prog: $class # SKIP no entry in tests/hardening_table.sh"; continue
        fi
        a="$(echo "$quick" | sed "s|@|$T|g") ${a#+}" ;;
    esac
    # shellcheck disable=SC2086
    $BINDIR/$prog -o "$O/result.tsv" $a > "$T/stdout" 2> "$T/stderr"
    rc=$?
    lines=$(wc -l < "$T/stderr")
    left=$(ls -A "$O")
    if [ $rc -eq 2 ] && [ "$lines" -eq 1 ] && grep -Eq "^$prog: $re" "$T/stderr" && [ -z "$left" ]; then
      ok "$prog: $class"
    else
      notok "$prog: $class (status $rc, $lines stderr lines: $(head -c 300 "$T/stderr"), left: $left)"
    fi
    rm -rf "$O"; mkdir -p "$O"
  done
done
