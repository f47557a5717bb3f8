#!/usr/bin/env bash
# Mutation check (`make mutants`): applies each hand-written mutant of tests/mutants/mutants.txt, one at a time, to a
# scratch copy of the tree (build-mutants/src, with its own build dir build-mutants/src/build kept between mutants and
# runs, so each mutant is an incremental rebuild; ccache is used when installed), rebuilds, runs the tests and prints
# KILLED / SURVIVED per mutant with the test(s) that failed.
#
#   run_mutants.sh [--quick] [--check] [--only ID[,ID...]] [--jobs N] [--list FILE]
#
#   (default)  full mode: builds everything and runs ctest (minus tests labelled `long` and the list's own checks
#              mutants.*, per-test timeout 300 s)
#   --quick    builds only the test binaries named by the mutants' `quick:` lines and runs those filters
#   --check    only checks that every mutant applies to the current tree (each find text occurs exactly once)
#   --only     runs the listed mutants only
#
# Exit status: 0 when every mutant applies, builds and is killed (and the unmutated baseline passes); 1 when a
# mutant survives, does not apply or does not build, or the baseline fails; 2 on bad usage or a malformed list.
set -u -o pipefail
shopt -u patsub_replacement 2>/dev/null || true  # a '&' in a replacement is literal

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
LIST=$ROOT/tests/mutants/mutants.txt
WORK=${MUTANTS_DIR:-$ROOT/build-mutants}
MODE=full
ONLY=""
JOBS=$(nproc)
CTEST_TIMEOUT=${MUTANTS_TEST_TIMEOUT:-300}  # s per ctest test / per quick binary run (a mutant may hang a test)

while [ $# -gt 0 ]; do
  case "$1" in
    --quick) MODE=quick ;;
    --check) MODE=check ;;
    --only) ONLY=${2:?--only needs a list of ids}; shift ;;
    --jobs) JOBS=${2:?--jobs needs a number}; shift ;;
    --list) LIST=${2:?--list needs a file}; shift ;;
    -h|--help) sed -n '2,/^set /{/^#/p}' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "run_mutants.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
  shift
done

# ---- the list --------------------------------------------------------------------------------------------------
IDS=() WHAT=() EDITS=() QUICK=()  # EDITS[i]: lines "file<US>find<US>replace"; QUICK[i]: lines "binary<US>filter"
US=$'\x1f'
parse_list() {
  local line key val n=-1 lineno=0 file="" pending_find="" have_find=0
  local -A seen=()
  while IFS= read -r line || [ -n "$line" ]; do
    lineno=$((lineno + 1))
    [[ $line =~ ^[[:space:]]*# ]] && continue
    if [[ $line =~ ^[[:space:]]*$ ]]; then continue; fi
    if [[ ! $line =~ ^([a-z]+):[[:space:]]?(.*)$ ]]; then
      echo "$LIST:$lineno:1: expected 'key: value'" >&2; exit 2
    fi
    key=${BASH_REMATCH[1]}
    val=${BASH_REMATCH[2]}
    # Values are the rest of the line after "key:" and the blanks that align them (find/replace keep inner text).
    val=${val#"${val%%[![:space:]]*}"}
    case "$key" in
      mutant)
        if [ $have_find = 1 ]; then echo "$LIST:$((lineno - 1)):1: find without replace" >&2; exit 2; fi
        [[ $val =~ ^[A-Za-z0-9_]+$ ]] || { echo "$LIST:$lineno:9: bad mutant id '$val'" >&2; exit 2; }
        [ -z "${seen[$val]:-}" ] || { echo "$LIST:$lineno:9: duplicate mutant id '$val'" >&2; exit 2; }
        seen[$val]=1
        n=$((n + 1)); IDS[n]=$val; WHAT[n]=""; EDITS[n]=""; QUICK[n]=""; file="" ;;
      what|file|find|replace|quick)
        [ $n -ge 0 ] || { echo "$LIST:$lineno:1: '$key' before the first 'mutant:'" >&2; exit 2; }
        case "$key" in
          what) WHAT[n]=$val ;;
          file) file=$val
            [ -f "$ROOT/$file" ] || { echo "$LIST:$lineno:7: no such file '$file'" >&2; exit 2; } ;;
          find)
            [ -n "$file" ] || { echo "$LIST:$lineno:1: 'find' before 'file'" >&2; exit 2; }
            [ -n "$val" ] || { echo "$LIST:$lineno:7: empty find text" >&2; exit 2; }
            [ $have_find = 0 ] || { echo "$LIST:$lineno:1: two finds without a replace" >&2; exit 2; }
            pending_find=$val; have_find=1 ;;
          replace)
            [ $have_find = 1 ] || { echo "$LIST:$lineno:1: 'replace' without 'find'" >&2; exit 2; }
            EDITS[n]+="$file$US$pending_find$US$val"$'\n'; have_find=0 ;;
          quick)
            [[ $val =~ ^([A-Za-z0-9_]+)[[:space:]]+([^[:space:]]+)$ ]] ||
              { echo "$LIST:$lineno:8: expected 'quick: BINARY FILTER'" >&2; exit 2; }
            QUICK[n]+="${BASH_REMATCH[1]}$US${BASH_REMATCH[2]}"$'\n' ;;
        esac ;;
      *) echo "$LIST:$lineno:1: unknown key '$key'" >&2; exit 2 ;;
    esac
  done < "$LIST"
  [ $have_find = 0 ] || { echo "$LIST:$lineno:1: find without replace" >&2; exit 2; }
  for ((k = 0; k <= n; k++)); do
    [ -n "${EDITS[k]}" ] || { echo "$LIST: mutant ${IDS[k]} has no find/replace" >&2; exit 2; }
    [ -n "${QUICK[k]}" ] || { echo "$LIST: mutant ${IDS[k]} has no quick line" >&2; exit 2; }
  done
}
parse_list

SELECTED=()
for ((k = 0; k < ${#IDS[@]}; k++)); do
  if [ -z "$ONLY" ] || [[ ",$ONLY," == *",${IDS[k]},"* ]]; then SELECTED+=("$k"); fi
done
if [ -n "$ONLY" ]; then
  IFS=, read -ra wanted <<< "$ONLY"
  for id in "${wanted[@]}"; do
    found=0; for k in "${SELECTED[@]}"; do [ "${IDS[k]}" = "$id" ] && found=1; done
    [ $found = 1 ] || { echo "run_mutants.sh: no mutant '$id' in $LIST" >&2; exit 2; }
  done
fi

# ---- applying one mutant -----------------------------------------------------------------------------------------
count_in() {  # count_in TEXT NEEDLE: occurrences of NEEDLE in TEXT (non-overlapping)
  local rest=$1 needle=$2 c=0
  while [[ $rest == *"$needle"* ]]; do rest=${rest#*"$needle"}; c=$((c + 1)); done
  echo $c
}

# apply_edits K TREE [dry]: applies mutant K's edits to the files under TREE; prints why when a find text does not
# occur exactly once and returns 1 (then nothing is written).
apply_edits() {
  local k=$1 tree=$2 dry=${3:-} line file find repl content c bad=0
  local -A new=()
  while IFS= read -r line; do
    [ -n "$line" ] || continue
    IFS=$US read -r file find repl <<< "$line"
    if [ -n "${new[$file]+x}" ]; then content=${new[$file]}; else content=$(cat "$tree/$file"; printf x); content=${content%x}; fi
    c=$(count_in "$content" "$find")
    if [ "$c" != 1 ]; then
      echo "  ${IDS[k]}: '$find' occurs $c times in $file (must be exactly once): update $LIST" >&2
      bad=1
      continue
    fi
    new[$file]=${content/"$find"/"$repl"}
  done <<< "${EDITS[k]}"
  [ $bad = 0 ] || return 1
  [ -z "$dry" ] || return 0
  for file in "${!new[@]}"; do printf '%s' "${new[$file]}" > "$tree/$file"; done
}

edited_files() {  # the files mutant K edits, one a line
  local line file rest
  while IFS= read -r line; do
    [ -n "$line" ] || continue
    IFS=$US read -r file rest <<< "$line"
    echo "$file"
  done <<< "${EDITS[$1]}" | sort -u
}

NOT_APPLYING=()
for k in "${SELECTED[@]}"; do apply_edits "$k" "$ROOT" dry || NOT_APPLYING+=("${IDS[k]}"); done
if [ "$MODE" = check ]; then
  if [ ${#NOT_APPLYING[@]} -gt 0 ]; then
    echo "mutants: ${#NOT_APPLYING[@]} of ${#SELECTED[@]} do not apply: ${NOT_APPLYING[*]}" >&2
    exit 1
  fi
  echo "mutants: all ${#SELECTED[@]} apply to $ROOT"
  exit 0
fi

# ---- the scratch tree --------------------------------------------------------------------------------------------
SRC=$WORK/src
BUILD=$SRC/build
mkdir -p "$SRC"
exec 9> "$WORK/.lock"
flock -n 9 || { echo "run_mutants.sh: another run holds $WORK/.lock" >&2; exit 2; }

# Copy every tracked (and untracked, not ignored) file whose content differs, so unchanged files keep their mtimes
# and the build stays incremental; a file left mutated by an interrupted run differs and is restored. Files that
# are gone from the tree are removed from the copy (the test globs would still compile them).
sync_tree() {
  local f sum copied=0
  local -A want=() have=()
  if git -C "$ROOT" rev-parse --git-dir >/dev/null 2>&1; then
    mapfile -t files < <(git -C "$ROOT" ls-files -co --exclude-standard)
  else
    mapfile -t files < <(cd "$ROOT" && find . -path ./build -prune -o -path './build-*' -prune -o -path ./out -prune \
                          -o -type f -print | sed 's|^\./||')
  fi
  # One checksum pass over each tree (a process per file is slow on a loaded machine).
  while read -r sum f; do want[$f]=$sum; done < <(cd "$ROOT" && md5sum -- "${files[@]}" 2>/dev/null)
  while read -r sum f; do have[$f]=$sum; done < <(cd "$SRC" && md5sum -- "${files[@]}" 2>/dev/null)
  for f in "${!want[@]}"; do
    [ "${have[$f]:-}" = "${want[$f]}" ] && continue
    [[ $f == */* ]] && mkdir -p "$SRC/${f%/*}"
    cp "$ROOT/$f" "$SRC/$f"
    copied=$((copied + 1))
  done
  while IFS= read -r f; do
    [ -n "${want[$f]:-}" ] || { rm -f "$SRC/$f"; copied=$((copied + 1)); }
  done < <(cd "$SRC" && find . -path ./build -prune -o -type f -print | sed 's|^\./||')
  echo "mutants: scratch tree $SRC ($copied files updated)"
}
sync_tree

if [ ! -f "$BUILD/CMakeCache.txt" ]; then
  gen=(); command -v ninja >/dev/null && gen=(-G Ninja)
  launcher=(); command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  cmake -S "$SRC" -B "$BUILD" "${gen[@]}" "${launcher[@]}" -DCMAKE_BUILD_TYPE=Release >/dev/null || exit 1
fi
# With ccache, the copy's compile commands equal the main tree's relative to a base dir above both.
[ -z "${CCACHE_BASEDIR:-}" ] && export CCACHE_BASEDIR=$ROOT

LOG=$WORK/logs
mkdir -p "$LOG"

quick_binaries() {  # the distinct binaries named by the selected mutants' quick lines
  local k line bin rest
  for k in "${SELECTED[@]}"; do
    while IFS= read -r line; do
      [ -n "$line" ] || continue
      IFS=$US read -r bin rest <<< "$line"
      echo "$bin"
    done <<< "${QUICK[k]}"
  done | sort -u
}

build() {  # build LOGFILE: full mode everything, quick mode the quick binaries (which depend on the CLI)
  if [ "$MODE" = full ]; then
    cmake --build "$BUILD" -j "$JOBS" > "$1" 2>&1
  else
    local targets; mapfile -t targets < <(quick_binaries)
    cmake --build "$BUILD" -j "$JOBS" --target "${targets[@]}" > "$1" 2>&1
  fi
}

# run_tests K LOGFILE: runs mutant K's tests (quick) or the suite (full); prints the failing tests, one a line
# ("binary: Suite.Name" in quick mode, the ctest name in full mode); returns 0 when all passed.
run_tests() {
  local k=$1 log=$2 line bin filter rc status=0
  : > "$log"
  if [ "$MODE" = full ]; then
    rm -f "$BUILD/Testing/Temporary/LastTestsFailed.log"
    # mutants.* check this list against the tree, which a mutant changes on purpose: they are no killers.
    (cd "$BUILD" && ctest -j "$JOBS" --timeout "$CTEST_TIMEOUT" -LE long -E '^mutants\.' --output-on-failure) \
      >> "$log" 2>&1 || status=1
    if [ $status = 1 ]; then
      if [ -s "$BUILD/Testing/Temporary/LastTestsFailed.log" ]; then
        sed 's/^[0-9]*://; s/  # GetParam() = .*//' "$BUILD/Testing/Temporary/LastTestsFailed.log"
      else
        echo "ctest failed (see $log)"
      fi
    fi
    return $status
  fi
  while IFS= read -r line; do
    [ -n "$line" ] || continue
    IFS=$US read -r bin filter <<< "$line"
    echo "== $bin --gtest_filter=$filter" >> "$log"
    (cd "$BUILD/tests" && timeout "$CTEST_TIMEOUT" "./$bin" --gtest_filter="$filter" --gtest_brief=1) >> "$log" 2>&1
    rc=$?
    if [ $rc != 0 ]; then
      status=1
      local failed
      failed=$(sed -n "/^== $bin --gtest_filter=/,\$p" "$log" | sed -n 's/^\[  FAILED  \] \([A-Za-z0-9_/.]*\).*/\1/p' |
               grep -v '^$' | sort -u | grep '\.' || true)
      if [ -n "$failed" ]; then
        sed "s/^/$bin: /" <<< "$failed"
      elif [ $rc = 124 ]; then
        echo "$bin: timed out (${CTEST_TIMEOUT} s) with filter $filter"
      else
        echo "$bin: exit $rc with filter $filter (crash?)"
      fi
    fi
  done <<< "${QUICK[k]}"
  return $status
}

restore() {  # restore K: puts back the original files (a fresh mtime, so the next build recompiles them)
  local f
  while IFS= read -r f; do cp "$ROOT/$f" "$SRC/$f"; done < <(edited_files "$1")
}

# ---- baseline, then one mutant at a time -------------------------------------------------------------------------
fmt_time() { printf '%d:%02d' $(($1 / 60)) $(($1 % 60)); }
START=$SECONDS
echo "mutants: $MODE mode, ${#SELECTED[@]} mutants, jobs $JOBS; logs in $LOG"
t0=$SECONDS
if ! build "$LOG/baseline.build.log"; then
  tail -20 "$LOG/baseline.build.log" >&2
  echo "mutants: the unmutated tree does not build (see $LOG/baseline.build.log)" >&2
  exit 1
fi
echo "mutants: baseline built in $(fmt_time $((SECONDS - t0)))"
t0=$SECONDS
BASE_FAILED=""
if [ "$MODE" = quick ]; then
  for k in "${SELECTED[@]}"; do
    f=$(run_tests "$k" "$LOG/baseline.${IDS[k]}.test.log") || BASE_FAILED+="$f"$'\n'
  done
else
  BASE_FAILED=$(run_tests -1 "$LOG/baseline.test.log") || true
fi
if [ -n "$BASE_FAILED" ]; then
  echo "mutants: the unmutated tree fails its tests, so kills would mean nothing:" >&2
  sort -u <<< "$BASE_FAILED" | sed '/^$/d; s/^/  /' >&2
  exit 1
fi
echo "mutants: baseline passes ($(fmt_time $((SECONDS - t0))))"

RESULT=() KILLERS=() TIMES=()
failures=0
for k in "${SELECTED[@]}"; do
  id=${IDS[k]}
  t0=$SECONDS
  if ! apply_edits "$k" "$SRC"; then
    RESULT[k]="NOT-APPLIED"; KILLERS[k]="find text not found exactly once (see above)"; failures=$((failures + 1))
  elif ! build "$LOG/$id.build.log"; then
    RESULT[k]="NO-BUILD"; KILLERS[k]="does not compile: fix the mutant (see $LOG/$id.build.log)"; failures=$((failures + 1))
  else
    killed=$(run_tests "$k" "$LOG/$id.test.log")
    if [ -n "$killed" ]; then
      RESULT[k]="KILLED"
      printf '%s\n' "$killed" > "$LOG/$id.killers"
      # The first few killing tests (all of them in $LOG/ID.killers).
      nk=$(wc -l <<< "$killed")
      KILLERS[k]=$(head -4 <<< "$killed" | paste -sd, | sed 's/,/, /g')
      [ "$nk" -le 4 ] || KILLERS[k]+=" and $((nk - 4)) more"
    else
      RESULT[k]="SURVIVED"; KILLERS[k]="-"; failures=$((failures + 1))
    fi
  fi
  restore "$k"
  TIMES[k]=$((SECONDS - t0))
  printf 'mutants: %-32s %-11s %5s  %s\n' "$id" "${RESULT[k]}" "$(fmt_time "${TIMES[k]}")" "${KILLERS[k]}"
done
# Leave the build matching the unmutated tree (the next run starts from it).
build "$LOG/final.build.log" || true

echo
echo "| mutant | what it breaks | result | killed by ($MODE mode) |"
echo "|---|---|---|---|"
for k in "${SELECTED[@]}"; do
  echo "| \`${IDS[k]}\` | ${WHAT[k]} | ${RESULT[k]} | ${KILLERS[k]} |"
done
echo
killed=0; for k in "${SELECTED[@]}"; do [ "${RESULT[k]}" = KILLED ] && killed=$((killed + 1)); done
echo "mutants: $killed of ${#SELECTED[@]} killed ($MODE mode, $(fmt_time $((SECONDS - START))) wall)"
[ $failures = 0 ]
