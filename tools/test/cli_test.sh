#!/usr/bin/env bash
# End-to-end tests of nonlocal_smooth: cli_test.sh TOOL WORKDIR CASE
# Small deterministic inputs (300 points on a cube, K = 10), so every case takes well under a second.
set -u
TOOL=$1
WORK=$2
CASE=$3
rm -rf "$WORK/$CASE"
mkdir -p "$WORK/$CASE"
cd "$WORK/$CASE" || exit 1

fail() { echo "FAIL [$CASE]: $*" >&2; exit 1; }

# Runs the tool; sets RC, OUT (stdout) and ERR (stderr).
run() {
  "$TOOL" "$@" >stdout.txt 2>stderr.txt
  RC=$?
  OUT=$(cat stdout.txt)
  ERR=$(cat stderr.txt)
}

expect_rc() { [ "$RC" -eq "$1" ] || fail "exit code $RC, expected $1; stderr: $ERR"; }
expect_err() { grep -q -- "$1" stderr.txt || fail "stderr does not contain '$1': $ERR"; }
expect_one_line_error() {
  [ "$(wc -l < stderr.txt)" -eq 1 ] || fail "expected a one-line error, got: $ERR"
  expect_err "^nonlocal_smooth: error: "
}
# Usage: expect_failure CODE MESSAGE ARGS...
expect_failure() {
  local code=$1 msg=$2
  shift 2
  run "$@"
  expect_rc "$code"
  expect_one_line_error
  expect_err "$msg"
}
no_temp_files() {
  if ls -a | grep -q 'nonlocal-tmp'; then fail "temporary file left: $(ls -a)"; fi
}

# 300 points on the faces of a cube (sharp edges), jittered deterministically.
make_points() {
  awk -v mode="$1" 'BEGIN {
    for (i = 0; i < 300; ++i) {
      f = i % 6; u = (i * 0.6180339887) % 1; v = (i * 0.7548776662 + 0.5) % 1;
      u = 2 * u - 1; v = 2 * v - 1; w = 0.01 * sin(i * 12.9898);
      if (f == 0) { x = 1 + w; y = u; z = v; nx = 1; ny = 0; nz = 0 }
      if (f == 1) { x = -1 + w; y = u; z = v; nx = -1; ny = 0; nz = 0 }
      if (f == 2) { x = u; y = 1 + w; z = v; nx = 0; ny = 1; nz = 0 }
      if (f == 3) { x = u; y = -1 + w; z = v; nx = 0; ny = -1; nz = 0 }
      if (f == 4) { x = u; y = v; z = 1 + w; nx = 0; ny = 0; nz = 1 }
      if (f == 5) { x = u; y = v; z = -1 + w; nx = 0; ny = 0; nz = -1 }
      if (mode == "xyz") printf "%.9f %.9f %.9f\n", x, y, z
      else if (mode == "pwn") printf "%.9f %.9f %.9f %g %g %g\n", x, y, z, nx, ny, nz
      else if (mode == "extra") printf "%.9f %.9f %.9f %g %g %g %d %.3f\n", x, y, z, nx, ny, nz, i, i / 7
      else if (mode == "ply") printf "%.9f %.9f %.9f %g %g %g %d %d %d %.6f %d\n", x, y, z, nx, ny, nz, (i * 7) % 256, (i * 13) % 256, (i * 29) % 256, i / 3, i * 1000 - 150000
    }
  }'
}
make_ply() {
  printf 'ply\nformat ascii 1.0\ncomment test input\nelement vertex 300\nproperty double x\nproperty double y\nproperty double z\n'
  printf 'property float nx\nproperty float ny\nproperty float nz\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n'
  printf 'property float intensity\nproperty int label\nend_header\n'
  make_points ply
}
make_inputs() {
  make_points xyz > in.xyz
  make_points pwn > in.pwn
  make_points extra > extra.xyz
  { printf 'OFF\n300 0 0\n'; make_points xyz; } > in.off
  make_ply > in.ply
}

# The named vertex properties of an ASCII PLY file, one line per vertex, in the order asked.
ply_columns() {
  local file=$1
  shift
  awk -v names="$*" 'BEGIN { n = split(names, want, " ") }
    body { line = ""; for (i = 1; i <= n; ++i) line = line (i > 1 ? " " : "") $(col[want[i]]); print line; next }
    /^property/ && !/^property list/ { col[$3] = ++ncol }
    /^end_header/ { body = 1; for (i = 1; i <= n; ++i) if (!(want[i] in col)) { print "missing " want[i]; exit 1 } }' "$file"
}
PLY_PROPS="x y z nx ny nz red green blue intensity label"
# Compares columns FROM..TO of two whitespace-separated files numerically (relative 1e-6).
same_columns() {
  awk -v from="$3" -v to="$4" 'NR == FNR { line[FNR] = $0; n = FNR; next }
    { split(line[FNR], a); for (c = from; c <= to; ++c) { d = a[c] - $c; s = (a[c] < 0 ? -a[c] : a[c]) + 1e-300;
        if ((d < 0 ? -d : d) > 1e-6 * s + 1e-12) { print "line " FNR " column " c ": " a[c] " vs " $c; bad = 1; exit } } }
    END { if (!bad && FNR != n) { print "line counts differ"; bad = 1 } exit bad }' "$1" "$2"
}
# At least one coordinate moved.
coordinates_changed() {
  awk 'NR == FNR { line[FNR] = $0; next } { split(line[FNR], a); if (a[1] != $1 || a[2] != $2 || a[3] != $3) moved = 1 }
       END { exit !moved }' "$1" "$2"
}

make_inputs
# The default (improved) variant with K = 10; the paper's cases add --variant paper --theta 0.05.
SMALL=(-k 10)
PAPER=(-k 10 --variant paper --theta 0.05)

case "$CASE" in
help)
  run --help; expect_rc 0
  echo "$OUT" | grep -q "^Usage: nonlocal_smooth INPUT OUTPUT" || fail "no usage line"
  for o in --neighbors --threshold --iterations --scheme --max-similar --sequential --threads --variant \
           --in-place --force --quiet --binary --ascii --version --radius --peer-window --wide-fit-size --move-fraction --theta \
           --descriptor-frame; do
    echo "$OUT" | grep -q -- "$o" || fail "--help does not mention $o"
  done
  # The default (improved) algorithm and its options first, then the paper's with its own.
  improved=$(echo "$OUT" | grep -n "^Improved variant (the default):" | cut -d: -f1)
  paper=$(echo "$OUT" | grep -n "^Paper's variant (--variant paper):" | cut -d: -f1)
  window=$(echo "$OUT" | grep -n -- "--peer-window W" | cut -d: -f1)
  theta=$(echo "$OUT" | grep -n -- "--theta T" | cut -d: -f1)
  [ -n "$improved" ] && [ -n "$paper" ] && [ -n "$window" ] && [ -n "$theta" ] || fail "--help lacks the variants' sections"
  [ "$improved" -lt "$window" ] && [ "$window" -lt "$paper" ] && [ "$paper" -lt "$theta" ] ||
    fail "--help: the improved variant's options must come first, then the paper's"
  echo "$OUT" | grep -q -- "--descriptor \|--frame\|--update" && fail "--help mentions a removed option"
  run --version; expect_rc 0
  echo "$OUT" | grep -q "^nonlocal_smooth [0-9]" || fail "bad version: $OUT"
  run; expect_rc 2; expect_one_line_error
  ;;
ply_properties)
  run "${SMALL[@]}" in.ply out.ply; expect_rc 0
  head -2 out.ply | grep -q "format ascii" || fail "ASCII input did not give ASCII output"
  for p in nx red green blue intensity label; do grep -q "^property [a-z]* $p\$" out.ply || fail "property $p lost"; done
  grep -q "^comment test input" out.ply || fail "comment lost"
  ply_columns in.ply $PLY_PROPS > a.txt; ply_columns out.ply $PLY_PROPS > b.txt
  same_columns a.txt b.txt 4 11 || fail "per-point properties changed"
  coordinates_changed a.txt b.txt || fail "no point moved"
  ;;
ply_encoding)
  run "${SMALL[@]}" --binary in.ply bin.ply; expect_rc 0
  head -2 bin.ply | grep -q "format binary_little_endian" || fail "--binary ignored"
  run "${SMALL[@]}" bin.ply bin2.ply; expect_rc 0
  head -2 bin2.ply | grep -q "format binary_little_endian" || fail "binary input did not give binary output"
  run "${SMALL[@]}" --ascii bin.ply ascii.ply; expect_rc 0
  head -2 ascii.ply | grep -q "format ascii" || fail "--ascii ignored"
  ply_columns in.ply $PLY_PROPS > a.txt; ply_columns ascii.ply $PLY_PROPS > b.txt
  same_columns a.txt b.txt 4 11 || fail "properties changed through binary PLY"
  run "${SMALL[@]}" in.xyz fromxyz.ply; expect_rc 0
  head -2 fromxyz.ply | grep -q "format binary" || fail "non-PLY input should give binary PLY by default"
  expect_failure 2 "apply to PLY output only" "${SMALL[@]}" --binary in.ply out.xyz
  ;;
text_formats)
  run "${SMALL[@]}" in.xyz out.xyz; expect_rc 0
  [ "$(wc -l < out.xyz)" -eq 300 ] || fail "XYZ output has $(wc -l < out.xyz) lines"
  coordinates_changed in.xyz out.xyz || fail "no point moved (XYZ)"
  run "${SMALL[@]}" in.pwn out.pwn; expect_rc 0
  same_columns in.pwn out.pwn 4 6 || fail "PWN normals changed"
  # XYZ holds x y z [nx ny nz]: further columns are named as not kept, and --in-place is refused.
  run "${SMALL[@]}" extra.xyz extra_out.xyz; expect_rc 0
  expect_err "warning: not kept from the input: columns 7 to 8"
  same_columns extra.xyz extra_out.xyz 4 6 || fail "XYZ normals changed"
  cp extra.xyz extra_copy.xyz
  expect_failure 1 "cannot be kept; write to a new file instead of --in-place" "${SMALL[@]}" --in-place extra_copy.xyz
  cmp -s extra.xyz extra_copy.xyz || fail "refused --in-place changed the input"
  run "${SMALL[@]}" in.off out.off; expect_rc 0
  head -2 out.off | tr '\n' ' ' | grep -q "^OFF 300 0 0" || fail "bad OFF header"
  # A UTF-8 byte order mark and CRLF line ends (Windows editors) are read as the plain file.
  { printf '\357\273\277'; awk '{ printf "%s\r\n", $0 }' in.xyz; } > bom.xyz
  run "${SMALL[@]}" bom.xyz bom_out.xyz; expect_rc 0
  cmp -s out.xyz bom_out.xyz || fail "BOM/CRLF XYZ input gave a different result"
  { printf '\357\273\277'; cat in.off; } > bom.off
  run "${SMALL[@]}" bom.off bom_out.off; expect_rc 0
  cmp -s out.off bom_out.off || fail "BOM OFF input gave a different result"
  cp in.xyz UPPER.XYZ
  run "${SMALL[@]}" UPPER.XYZ upper_out.Ply; expect_rc 0
  # Cross-format: properties the output format cannot store are reported, not silently lost.
  run "${SMALL[@]}" in.ply lossy.xyz; expect_rc 0
  expect_err "warning: XYZ output cannot store the properties red, green, blue, intensity, label"
  run "${SMALL[@]}" -q in.ply lossy2.xyz; expect_rc 0
  [ ! -s stderr.txt ] || fail "--quiet printed: $ERR"
  [ -z "$OUT" ] || fail "--quiet printed a summary"
  expect_failure 1 "PWN needs normals" "${SMALL[@]}" in.xyz nonormals.pwn
  [ ! -e nonormals.pwn ] || fail "output written after an error"
  ;;
bad_input)
  expect_failure 1 "No such file" "${SMALL[@]}" missing.xyz out.xyz
  mkdir dir.xyz
  expect_failure 1 "is a directory" "${SMALL[@]}" dir.xyz out.xyz
  : > empty.xyz
  expect_failure 1 "empty" "${SMALL[@]}" empty.xyz out.xyz
  printf 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nend_header\n' > bad.ply
  expect_failure 1 "malformed PLY" "${SMALL[@]}" bad.ply out.xyz
  printf '1 2 3\n4 five 6\n' > word.xyz
  expect_failure 1 "malformed XYZ file (line 2 of file (expected point coordinates))" "${SMALL[@]}" word.xyz out.xyz
  { head -5 in.xyz; echo "nan 0 0"; tail -n +6 in.xyz; } > nan.xyz
  expect_failure 1 "malformed XYZ file (line 6 of file" "${SMALL[@]}" nan.xyz out.xyz
  printf 'OFF\n300 0 0\n0 0 0\n' > short.off
  expect_failure 1 "announces 300 vertices, more than the 7 bytes after it can hold" "${SMALL[@]}" short.off out.xyz
  { printf "OFF\n3 0 0\n0 0 0\n1 1 1\n"; } > short2.off
  expect_failure 1 "announces 3 vertices, vertex 2 is missing" "${SMALL[@]}" short2.off out.xyz
  head -8 in.xyz > few.xyz
  expect_failure 1 "has 8 points, too few for K = 10" "${SMALL[@]}" few.xyz out.xyz
  for i in 1 2 3 4 5 6 7 8 9 10 11 12; do echo "1 2 3"; done > same.xyz
  run "${SMALL[@]}" same.xyz out.xyz; expect_rc 1; expect_one_line_error
  cp in.xyz in.txt
  expect_failure 2 "INPUT 'in.txt': unsupported extension" "${SMALL[@]}" in.txt out.xyz
  expect_failure 2 "OUTPUT 'out.obj': unsupported extension" "${SMALL[@]}" in.xyz out.obj
  cp in.xyz scan.las
  expect_failure 2 "INPUT 'scan.las': LAS/LAZ files are not supported" "${SMALL[@]}" scan.las out.xyz
  # Headers claiming more vertices than the file can hold: refused at once, nothing reserved.
  for n in 1000000000000 2147483648; do
    { printf 'ply\nformat ascii 1.0\nelement vertex %s\nproperty float x\nproperty float y\nproperty float z\nend_header\n' $n
      head -20 in.xyz; } > lying.ply
    expect_failure 1 "announces $n items of element 'vertex', more than the" "${SMALL[@]}" lying.ply out.xyz
    { printf 'ply\nformat binary_little_endian 1.0\nelement vertex %s\nproperty float x\nproperty float y\nproperty float z\nend_header\n' $n
      head -c 240 /dev/zero; } > lying_binary.ply
    expect_failure 1 "announces $n items of element 'vertex', more than the 240 bytes" "${SMALL[@]}" lying_binary.ply out.xyz
  done
  # OFF counts are 32-bit integers for CGAL's scanner: larger ones are a malformed header.
  for n in 1000000000000 2147483648 2147483647; do
    { printf 'OFF\n%s 0 0\n' $n; head -20 in.xyz; } > lying.off
    if [ $n = 2147483647 ]; then message="announces $n vertices, more than the"; else message="malformed OFF file"; fi
    expect_failure 1 "$message" "${SMALL[@]}" lying.off out.xyz
  done
  printf 'ply\nformat ascii 1.0\nproperty float x\nelement vertex 1\nend_header\n1\n' > early.ply
  expect_failure 1 "property before any element" "${SMALL[@]}" early.ply out.xyz
  if [ "$(id -u)" -ne 0 ]; then
    cp in.xyz locked.xyz; chmod 000 locked.xyz
    expect_failure 1 "Permission denied" "${SMALL[@]}" locked.xyz out.xyz
  fi
  [ ! -e out.xyz ] || fail "output written after an error"
  no_temp_files
  ;;
bad_options)
  expect_failure 2 "unknown option '--frobnicate'" in.xyz out.xyz --frobnicate
  expect_failure 2 "expected an integer" in.xyz out.xyz -k ten
  expect_failure 2 "expected an integer in \[3," in.xyz out.xyz --neighbors 1
  expect_failure 2 "expected a number > 0" in.xyz out.xyz --theta 0
  expect_failure 2 "expected a number > 0" in.xyz out.xyz --threshold=-0.1
  expect_failure 2 "expected an integer in \[1, 100\]" in.xyz out.xyz --iterations 0
  expect_failure 2 "--scheme" in.xyz out.xyz --scheme 3
  expect_failure 2 "--threads" in.xyz out.xyz --threads 0
  expect_failure 2 "exclude" in.xyz out.xyz --threads 2 --sequential
  expect_failure 2 "one of improved|paper|default" in.xyz out.xyz --variant fancy
  expect_failure 2 "missing value" in.xyz out.xyz --variant paper --max-similar
  # The component overrides are gone (the library has one variant parameter).
  expect_failure 2 "unknown option '--frame'" in.xyz out.xyz --variant paper --frame mst
  expect_failure 2 "unknown option '--descriptor'" in.xyz out.xyz --descriptor rpca
  expect_failure 2 "unknown option '--update'" in.xyz out.xyz --update normal-height
  expect_failure 2 "too many arguments" in.xyz out.xyz extra.xyz
  [ ! -e out.xyz ] || fail "output written after a usage error"
  ;;
overwrite)
  sum=$(cksum < in.xyz)
  expect_failure 2 "is the INPUT file; use --in-place" "${SMALL[@]}" in.xyz in.xyz
  expect_failure 2 "is the INPUT file" "${SMALL[@]}" in.xyz ./in.xyz
  ln -s in.xyz link.xyz
  expect_failure 2 "is the INPUT file" "${SMALL[@]}" in.xyz link.xyz
  ln in.xyz hard.xyz
  expect_failure 2 "is the INPUT file" "${SMALL[@]}" hard.xyz in.xyz
  [ "$(cksum < in.xyz)" = "$sum" ] || fail "input modified"
  echo precious > taken.xyz
  expect_failure 2 "exists; use --force" "${SMALL[@]}" in.xyz taken.xyz
  [ "$(cat taken.xyz)" = precious ] || fail "existing output modified without --force"
  run "${SMALL[@]}" --force in.xyz taken.xyz; expect_rc 0
  [ "$(wc -l < taken.xyz)" -eq 300 ] || fail "--force did not write"
  # Through a symbolic link the file pointed to is replaced (atomically, next to it); the link stays.
  mkdir real
  echo precious > real/kept.xyz; ln -s real/kept.xyz out_link.xyz
  expect_failure 2 "exists; use --force" "${SMALL[@]}" in.xyz out_link.xyz
  run "${SMALL[@]}" --force in.xyz out_link.xyz; expect_rc 0
  [ -L out_link.xyz ] || fail "the output link was replaced by a file"
  [ "$(wc -l < real/kept.xyz)" -eq 300 ] || fail "the link's target was not written"
  ln -s real/new.xyz dangling.xyz
  run "${SMALL[@]}" in.xyz dangling.xyz; expect_rc 0
  [ -L dangling.xyz ] || fail "the dangling output link was replaced by a file"
  [ "$(wc -l < real/new.xyz)" -eq 300 ] || fail "the dangling link's target was not created"
  (cd real && no_temp_files)
  [ "$(cksum < in.xyz)" = "$sum" ] || fail "input modified"
  mkdir outdir.xyz
  expect_failure 2 "is a directory" "${SMALL[@]}" --force in.xyz outdir.xyz
  expect_failure 1 "does not exist" "${SMALL[@]}" in.xyz nodir/out.xyz
  no_temp_files
  ;;
in_place)
  cp in.ply work.ply
  run "${SMALL[@]}" --in-place work.ply; expect_rc 0
  ply_columns in.ply $PLY_PROPS > a.txt; ply_columns work.ply $PLY_PROPS > b.txt
  coordinates_changed a.txt b.txt || fail "--in-place did not smooth"
  same_columns a.txt b.txt 4 11 || fail "--in-place lost properties"
  cp in.xyz work.xyz
  run "${SMALL[@]}" --in-place work.xyz work.xyz; expect_rc 0
  coordinates_changed in.xyz work.xyz || fail "--in-place with OUTPUT = INPUT did not smooth"
  expect_failure 2 "OUTPUT must be omitted or be INPUT" "${SMALL[@]}" --in-place work.xyz in.xyz
  # Through a symbolic link the file pointed to is replaced, the link stays a link.
  cp in.xyz target.xyz; ln -s target.xyz alias.xyz
  run "${SMALL[@]}" --in-place alias.xyz; expect_rc 0
  [ -L alias.xyz ] || fail "--in-place replaced the symbolic link"
  coordinates_changed in.xyz target.xyz || fail "--in-place through a link did not smooth the target"
  # Data the tool cannot keep (faces) must not vanish from the user's file.
  { printf 'OFF\n300 1 0\n'; make_points xyz; echo "3 0 1 2"; } > mesh.off
  sum=$(cksum < mesh.off)
  expect_failure 1 "cannot be kept" "${SMALL[@]}" --in-place mesh.off
  [ "$(cksum < mesh.off)" = "$sum" ] || fail "mesh modified"
  no_temp_files
  ;;
interrupt)
  NONLOCAL_SMOOTH_TEST_INTERRUPT=1 "$TOOL" "${SMALL[@]}" in.xyz out.xyz >stdout.txt 2>stderr.txt
  RC=$?; ERR=$(cat stderr.txt)
  expect_rc 130
  expect_err "interrupted, output not written"
  [ ! -e out.xyz ] || fail "output written after interruption"
  NONLOCAL_SMOOTH_TEST_INTERRUPT=1 "$TOOL" "${PAPER[@]}" in.xyz paper.xyz >stdout.txt 2>stderr.txt
  RC=$?; ERR=$(cat stderr.txt)
  expect_rc 130
  [ ! -e paper.xyz ] || fail "output written after interrupting the paper's variant"
  echo precious > old.xyz
  NONLOCAL_SMOOTH_TEST_INTERRUPT=1 "$TOOL" "${SMALL[@]}" --force --sequential in.xyz old.xyz >stdout.txt 2>stderr.txt
  RC=$?; ERR=$(cat stderr.txt)
  expect_rc 130
  [ "$(cat old.xyz)" = precious ] || fail "interruption damaged the existing output"
  no_temp_files
  ;;
summary)
  run "${PAPER[@]}" --iterations 2 --scheme 2 in.xyz out.xyz; expect_rc 0
  for s in "points                 300" "K = 10, theta = 0.05, iterations = 2, scheme = 2" "time (s)" \
           "descriptor frame = principal-axes, variant = paper, " "mean similar patches" "(iteration 2" \
           "mean displacement"; do
    echo "$OUT" | grep -qF "$s" || fail "summary lacks '$s': $OUT"
  done
  # The improved variant has no threshold or scheme, but a peer window (5K by default).
  run "${SMALL[@]}" --iterations 2 in.xyz default.xyz; expect_rc 0
  # The 300 points have sharp edges and almost no noise: their noise balls read an excess just above
  # the move fraction's limit, so the summary may give the fraction (0.99) before the iterations.
  echo "$OUT" | grep -qE "K = 10, peer window = 50, sheet fits = yes, wide fits = 40(, moves x 0\.9[0-9]*)?, iterations = 2, variant = improved \(default\)" || fail "default summary: $OUT"
  echo "$OUT" | grep -q "theta = \|scheme = " && fail "theta or scheme reported for the improved variant: $OUT"
  echo "$OUT" | grep -qF "mean weighted peers" || fail "improved summary lacks the peer count: $OUT"
  echo "$OUT" | grep -q "wide fits taken        [0-9.]*% (iteration 1), [0-9.]*% (iteration 2)$" ||
    fail "improved summary lacks the share of wide fits taken: $OUT"
  # The choice of the fits can be forced; the paper's variant has no such fits.
  run "${SMALL[@]}" --sheet-fits never in.xyz plain.xyz; expect_rc 0
  echo "$OUT" | grep -qF "sheet fits = no" || fail "--sheet-fits never not reported: $OUT"
  cmp -s default.xyz plain.xyz && fail "--sheet-fits never gave the result of the default"
  run "${PAPER[@]}" --sheet-fits always in.xyz paper.xyz; expect_rc 2
  expect_err "sheet-fits applies to the improved variant only"
  # Repeated points are smoothed once: the summary says how many positions are distinct.
  { cat in.xyz; head -12 in.xyz; } > repeated.xyz
  run "${SMALL[@]}" repeated.xyz repeated_out.xyz; expect_rc 0
  echo "$OUT" | grep -qF "points                 312 (300 distinct)" || fail "distinct points not reported: $OUT"
  # stderr is not a terminal here: plain progress lines, no carriage returns. The sequential path
  # reports every step; with threads, a progress thread reports at its own pace, and a run of a few
  # hundredths of a second on a loaded machine may end before it reports a step, so only the last
  # line is certain there.
  run "${SMALL[@]}" --sequential in.xyz progress.xyz; expect_rc 0
  expect_err "^smoothing [0-9]*0%$"
  expect_err "^smoothing done, "
  if grep -q $'\r' stderr.txt; then fail "carriage return in non-terminal progress"; fi
  run "${SMALL[@]}" in.xyz progress_parallel.xyz; expect_rc 0
  expect_err "^smoothing done, "
  if grep -q $'\r' stderr.txt; then fail "carriage return in non-terminal progress"; fi
  ;;
variants)
  run "${PAPER[@]}" in.xyz paper.xyz; expect_rc 0
  echo "$OUT" | grep -q "variant = paper, " || fail "variant not reported: $OUT"
  coordinates_changed in.xyz paper.xyz || fail "the paper's variant moved nothing"
  run "${SMALL[@]}" --variant improved in.xyz improved.xyz; expect_rc 0
  echo "$OUT" | grep -q "variant = improved, " || fail "improved variant not reported: $OUT"
  coordinates_changed in.xyz improved.xyz || fail "improved variant moved nothing"
  # No --variant, and --variant default, are the library's default: today the improved variant.
  run "${SMALL[@]}" in.xyz default.xyz; expect_rc 0
  echo "$OUT" | grep -q "variant = improved (default)" || fail "default variant not reported: $OUT"
  run "${SMALL[@]}" --variant default in.xyz default2.xyz; expect_rc 0
  cmp -s improved.xyz default.xyz && cmp -s improved.xyz default2.xyz || fail "the default is not the improved variant"
  cmp -s improved.xyz paper.xyz && fail "the paper's and the improved variant gave the same output"
  run "${SMALL[@]}" --peer-window 30 in.xyz window.xyz; expect_rc 0
  echo "$OUT" | grep -qF "peer window = 30" || fail "peer window not reported: $OUT"
  cmp -s improved.xyz window.xyz && fail "--peer-window changed nothing"
  # The wide fits: 4K by default at this K; another size, or none.
  run "${SMALL[@]}" --wide-fit-size 25 in.xyz wide.xyz; expect_rc 0
  echo "$OUT" | grep -qE "sheet fits = yes, wide fits = 25(, moves x [0-9.]*)?, iterations" || fail "wide fit size not reported: $OUT"
  cmp -s improved.xyz wide.xyz && fail "--wide-fit-size 25 changed nothing"
  run "${SMALL[@]}" --wide-fit-size 0 in.xyz narrow.xyz; expect_rc 0
  echo "$OUT" | grep -qF "wide fit" && fail "--wide-fit-size 0 still reports wide fits: $OUT"
  cmp -s improved.xyz narrow.xyz && fail "--wide-fit-size 0 changed nothing"
  # A given fraction of the moves: reported, and a different result.
  run "${SMALL[@]}" --move-fraction 0.5 in.xyz half.xyz; expect_rc 0
  echo "$OUT" | grep -qF "moves x 0.5" || fail "move fraction not reported: $OUT"
  cmp -s improved.xyz half.xyz && fail "--move-fraction 0.5 changed nothing"
  run "${PAPER[@]}" --descriptor-frame input-axes in.xyz axes.xyz; expect_rc 0
  echo "$OUT" | grep -qF "descriptor frame = input-axes" || fail "descriptor frame not reported: $OUT"
  run "${PAPER[@]}" --max-similar 5 --radius 0.5 in.xyz capped.xyz; expect_rc 0
  echo "$OUT" | grep -q "radius = 0.5, max similar = 5" || fail "cap or radius not reported: $OUT"
  # Each variant's options with the other variant: a usage error naming the option and the variant.
  paper_only="applies to the paper's variant only, not to the improved one"
  expect_failure 2 "--theta $paper_only (the default)$" "${SMALL[@]}" --theta 0.05 in.xyz x.xyz
  expect_failure 2 "--threshold $paper_only$" "${SMALL[@]}" --variant improved --threshold 0.05 in.xyz x.xyz
  expect_failure 2 "--scheme $paper_only (the default)$" "${SMALL[@]}" --variant default --scheme 2 in.xyz x.xyz
  expect_failure 2 "--max-similar $paper_only" "${SMALL[@]}" --max-similar 5 in.xyz x.xyz
  expect_failure 2 "--descriptor-frame $paper_only" "${SMALL[@]}" --descriptor-frame input-axes in.xyz x.xyz
  expect_failure 2 "--peer-window applies to the improved variant only, not to the paper's$" \
    "${PAPER[@]}" --peer-window 30 in.xyz x.xyz
  expect_failure 2 "--peer-window: the window (9) must hold at least the K = 10 points" "${SMALL[@]}" --peer-window 9 in.xyz x.xyz
  expect_failure 2 "--wide-fit-size applies to the improved variant only, not to the paper's$" \
    "${PAPER[@]}" --wide-fit-size 40 in.xyz x.xyz
  expect_failure 2 "--wide-fit-size: the wide patch (10) must be larger than K = 10, or 0 for none" \
    "${SMALL[@]}" --wide-fit-size 10 in.xyz x.xyz
  expect_failure 2 "--wide-fit-size is for k-nearest patches, not with --radius" \
    "${SMALL[@]}" --wide-fit-size 40 --radius 0.5 in.xyz x.xyz
  expect_failure 2 "--wide-fit-size: expected" "${SMALL[@]}" --wide-fit-size -1 in.xyz x.xyz
  expect_failure 2 "--move-fraction applies to the improved variant only, not to the paper's$" \
    "${PAPER[@]}" --move-fraction 0.5 in.xyz x.xyz
  expect_failure 2 "--move-fraction: expected a number > 0 and <= 1" "${SMALL[@]}" --move-fraction 1.5 in.xyz x.xyz
  expect_failure 2 "--move-fraction: expected a number > 0" "${SMALL[@]}" --move-fraction 0 in.xyz x.xyz
  # With a default K the library checks the size against the K it measures.
  expect_failure 1 "wide_fit_size must be 0 or larger than number_of_neighbors" --wide-fit-size 5 in.xyz x.xyz
  # A default K is at least 12: a smaller window is the library's error.
  expect_failure 1 "peer_window_size must be at least number_of_neighbors" --peer-window 11 in.xyz x.xyz
  [ ! -e x.xyz ] || fail "output written after a usage error"
  ;;
threads)
  run "${SMALL[@]}" --sequential in.xyz seq.xyz; expect_rc 0
  echo "$OUT" | grep -q ", sequential$" || fail "--sequential not reported: $OUT"
  run "${SMALL[@]}" --threads 2 in.xyz par.xyz; expect_rc 0
  run "${SMALL[@]}" in.xyz all.xyz; expect_rc 0
  cmp -s seq.xyz par.xyz || fail "--sequential and --threads 2 differ"
  cmp -s seq.xyz all.xyz || fail "--sequential and default threads differ"
  run "${PAPER[@]}" --sequential in.xyz paper_seq.xyz; expect_rc 0
  run "${PAPER[@]}" --threads 1 in.xyz paper_one.xyz; expect_rc 0
  run "${PAPER[@]}" in.xyz paper_all.xyz; expect_rc 0
  cmp -s paper_seq.xyz paper_one.xyz && cmp -s paper_seq.xyz paper_all.xyz || fail "the paper's variant: thread counts differ"
  ;;
tiles)
  # A run in tiles: 4 tiles of 75 points (K = 10, window 50, so at least 102 points a tile).
  run "${SMALL[@]}" --tile-points 102 in.ply tiles.ply; expect_rc 0
  echo "$OUT" | grep -q "(in tiles)" || fail "no tiled summary: $OUT"
  echo "$OUT" | grep -q "tiles                  4 of at most 102 points" || fail "not 4 tiles: $OUT"
  expect_err "not kept from the input (a run in tiles writes x, y, z only): vertex property nx"
  head -2 tiles.ply | grep -q "format ascii" || fail "ASCII input did not give ASCII output"
  grep -q "^element vertex 300" tiles.ply || fail "not 300 vertices"
  ply_columns in.ply x y z > a.txt; ply_columns tiles.ply x y z > b.txt
  coordinates_changed a.txt b.txt || fail "no point moved"
  run "${SMALL[@]}" --tile-points 102 --binary --quiet in.ply tiles_binary.ply; expect_rc 0
  [ -z "$OUT" ] || fail "--quiet printed: $OUT"
  head -2 tiles_binary.ply | grep -q "format binary_little_endian" || fail "--binary ignored"
  run "${SMALL[@]}" --max-memory 512 --quiet in.ply one_tile.ply; expect_rc 0
  expect_failure 2 "INPUT and OUTPUT must be PLY files" "${SMALL[@]}" --tile-points 102 in.xyz out.ply
  expect_failure 2 "INPUT and OUTPUT must be PLY files" "${SMALL[@]}" --tile-points 102 in.ply out.xyz
  expect_failure 2 "cannot run in tiles" "${PAPER[@]}" --tile-points 102 in.ply out.ply
  expect_failure 2 "exclude each other" "${SMALL[@]}" --tile-points 102 --max-memory 512 in.ply out.ply
  expect_failure 2 "--tile-points" "${SMALL[@]}" --tile-points 1 in.ply out.ply
  expect_failure 1 "twice the peer window" "${SMALL[@]}" --tile-points 60 in.ply out.ply
  expect_failure 1 "at least" "${SMALL[@]}" --max-memory 10 in.ply out.ply
  # Unreadable input: truncated binary data.
  head -c 2000 tiles_binary.ply > truncated.ply
  expect_failure 1 "truncated" "${SMALL[@]}" --tile-points 102 truncated.ply out.ply
  [ ! -e out.ply ] || fail "output written from a truncated input"
  NONLOCAL_SMOOTH_TEST_INTERRUPT=1 "$TOOL" "${SMALL[@]}" --tile-points 102 in.ply interrupted.ply >stdout.txt 2>stderr.txt
  RC=$?; ERR=$(cat stderr.txt)
  expect_rc 130
  [ ! -e interrupted.ply ] || fail "output written after interruption"
  if ls -a | grep -q 'nonlocal-tiles'; then fail "scratch directory left: $(ls -a)"; fi
  no_temp_files
  ;;
*)
  fail "unknown case"
  ;;
esac
echo "PASS [$CASE]"
