#!/usr/bin/env bash
# proofs/check.sh — run every Gappa proof of proofs/gappa/ and check the header's constants.
#
# Usage: proofs/check.sh <repo-root>
#
# For each proofs/gappa/*.g (sorted), prints one line PASS or FAIL:
#   * gappa must prove the script's goal: exit status 0 and no "Warning" or "Error" in its output
#     (a warning can mean that a rewriting hint was not verified, so it counts as a failure);
#   * every comment line of the form
#         # header: rtri::bounds::NAME<T> = LITERAL     (a specialization of a variable template)
#         # header: rtri::bounds::NAME = LITERAL        (a plain constant; T from its declaration)
#     names a constant of src/rtri.hpp and the value the script proves. The script must use that
#     exact LITERAL in one of its definitions (IDENT = LITERAL;), and the header's literal for
#     the constant must be a hexadecimal floating literal, exactly representable in T, and not
#     smaller than LITERAL. (Each constant is a threshold factor: a larger one only rejects more,
#     so the proof still covers it.)
# Then every `constexpr float|double NAME<float|double> = ...;` and `constexpr float|double NAME
# = ...;` in the header's namespace rtri::bounds must be named by some script, so no constant
# goes unproven.
# Exit status 0 only when everything passes; 1 when something fails; 2 on a usage error or when
# gappa is missing.
set -u

if [ "$#" -ne 1 ]; then
  echo "usage: proofs/check.sh <repo-root>" >&2
  exit 2
fi
root=$1
header="$root/src/rtri.hpp"
gdir="$root/proofs/gappa"

if ! command -v gappa >/dev/null 2>&1; then
  echo "check.sh: FAIL: gappa is not installed (Debian: apt-get install gappa); the proofs cannot be checked" >&2
  exit 2
fi
if [ ! -f "$header" ]; then
  echo "check.sh: FAIL: no header at $header" >&2
  exit 2
fi
shopt -s nullglob
scripts=("$gdir"/*.g)
if [ "${#scripts[@]}" -eq 0 ]; then
  echo "check.sh: FAIL: no Gappa scripts in $gdir" >&2
  exit 1
fi

# ---- exact hexadecimal floating literals ------------------------------------------------------
# parse_hex LITERAL  -> prints "m e" with value m * 2^e, m odd (or "0 0"); status 1 if malformed.
# Accepts 0xH[.H]p[+-]D with an optional f/F suffix. Status 2 when it has more than 15
# significant hex digits (more than any float or double holds, so it cannot be exact).
parse_hex() {
  local s=${1%[fF]}
  [[ $s =~ ^0[xX]([0-9a-fA-F]*)(\.([0-9a-fA-F]*))?[pP]([+-]?)([0-9]+)$ ]] || return 1
  local int=${BASH_REMATCH[1]} frac=${BASH_REMATCH[3]} sign=${BASH_REMATCH[4]} ex=${BASH_REMATCH[5]}
  [ -n "$int$frac" ] || return 1
  while [ -n "$frac" ] && [ "${frac: -1}" = 0 ]; do frac=${frac%0}; done
  local digits="$int$frac"
  while [ "${#digits}" -gt 1 ] && [ "${digits:0:1}" = 0 ]; do digits=${digits:1}; done
  [ "${#digits}" -le 15 ] || return 2
  local m=$((16#$digits)) e=$((10#$ex))
  [ "$sign" = - ] && e=$((-e))
  e=$((e - 4 * ${#frac}))
  if [ "$m" -eq 0 ]; then
    echo "0 0"
    return 0
  fi
  while [ $((m & 1)) -eq 0 ]; do
    m=$((m >> 1))
    e=$((e + 1))
  done
  echo "$m $e"
}
bitlen() {
  local m=$1 n=0
  while [ "$m" -gt 0 ]; do
    m=$((m >> 1))
    n=$((n + 1))
  done
  echo "$n"
}
# cmp_dyadic m1 e1 m2 e2 -> prints -1, 0 or 1 (sign of m1*2^e1 - m2*2^e2), for m1, m2 >= 0.
cmp_dyadic() {
  local m1=$1 e1=$2 m2=$3 e2=$4
  if [ "$m1" -eq 0 ] || [ "$m2" -eq 0 ]; then
    if [ "$m1" -eq "$m2" ]; then echo 0; elif [ "$m1" -eq 0 ]; then echo -1; else echo 1; fi
    return
  fi
  local t1=$(($(bitlen "$m1") + e1)) t2=$(($(bitlen "$m2") + e2))
  if [ "$t1" -ne "$t2" ]; then
    if [ "$t1" -gt "$t2" ]; then echo 1; else echo -1; fi
    return
  fi
  # Same magnitude: shift the one with the larger exponent; it then has the other's bit length.
  if [ "$e1" -gt "$e2" ]; then
    m1=$((m1 << (e1 - e2)))
  elif [ "$e2" -gt "$e1" ]; then
    m2=$((m2 << (e2 - e1)))
  fi
  if [ "$m1" -gt "$m2" ]; then echo 1; elif [ "$m1" -lt "$m2" ]; then echo -1; else echo 0; fi
}
# representable T m e -> status 0 when m * 2^e (m odd, > 0) is a finite value of T, normal or
# subnormal (fast_det_tiny is subnormal): at most p significant bits, no bit below the smallest
# subnormal 2^(emin-p+1), and below the overflow threshold.
representable() {
  local p emin emax
  case $1 in
    float) p=24 emin=-126 emax=127 ;;
    double) p=53 emin=-1022 emax=1023 ;;
    *) return 1 ;;
  esac
  local bl
  bl=$(bitlen "$2")
  local top=$((bl - 1 + $3))
  [ "$bl" -le "$p" ] && [ "$3" -ge $((emin - p + 1)) ] && [ "$top" -le "$emax" ]
}

# The header's namespace bounds block (constants live there).
bounds_block=$(sed -n '/^namespace bounds {/,/^}  *\/\/ namespace bounds/p' "$header")

# header_literal NAME T -> prints "TYPE LITERAL" for `NAME<T> = LITERAL;` (T = float|double) or,
# when T is empty, for `constexpr TYPE NAME = LITERAL;`, searched in the bounds block (or in the
# whole header for names outside rtri::bounds); status 1 unless exactly one match.
header_literal() {
  local name=$1 type=$2 text lines
  if [[ $name == rtri::bounds::* ]]; then text=$bounds_block; else text=$(cat "$header"); fi
  local short=${name##*::}
  if [ -n "$type" ]; then
    lines=$(printf '%s\n' "$text" | grep -E "(^|[^A-Za-z0-9_])${short}<${type}>[[:space:]]*=[[:space:]]*[^;]+;")
    [ -n "$lines" ] && [ "$(printf '%s\n' "$lines" | wc -l)" -eq 1 ] || return 1
    [[ $lines =~ ${short}\<${type}\>[[:space:]]*=[[:space:]]*([^;[:space:]]+)[[:space:]]*\; ]] || return 1
    echo "$type ${BASH_REMATCH[1]}"
  else
    lines=$(printf '%s\n' "$text" | grep -E "constexpr[[:space:]]+(float|double)[[:space:]]+${short}[[:space:]]*=[[:space:]]*[^;]+;")
    [ -n "$lines" ] && [ "$(printf '%s\n' "$lines" | wc -l)" -eq 1 ] || return 1
    [[ $lines =~ constexpr[[:space:]]+(float|double)[[:space:]]+${short}[[:space:]]*=[[:space:]]*([^;[:space:]]+)[[:space:]]*\; ]] || return 1
    echo "${BASH_REMATCH[1]} ${BASH_REMATCH[2]}"
  fi
}

failures=0
covered=" "
for f in "${scripts[@]}"; do
  base=$(basename "$f")
  problems=()
  notes=()
  out=$(gappa "$f" 2>&1)
  rc=$?
  if [ "$rc" -ne 0 ]; then
    problems+=("gappa exit status $rc: $(printf '%s' "$out" | tr '\n' ' ' | cut -c1-300)")
  elif printf '%s' "$out" | grep -qE 'Warning|Error'; then
    problems+=("gappa printed: $(printf '%s' "$out" | tr '\n' ' ' | cut -c1-300)")
  fi
  body=$(grep -v '^[[:space:]]*#' "$f")
  while IFS= read -r line; do
    if ! [[ $line =~ ^#[[:space:]]*header:[[:space:]]*([A-Za-z_:][A-Za-z0-9_:]*)(\<(float|double)\>)?[[:space:]]*=[[:space:]]*([^[:space:]]+)[[:space:]]*$ ]]; then
      problems+=("malformed header line: $line")
      continue
    fi
    name=${BASH_REMATCH[1]} type=${BASH_REMATCH[3]} proven=${BASH_REMATCH[4]}
    label=$name
    [ -n "$type" ] && label="$name<$type>"
    covered="$covered${label##*::} "
    lit_re=$(printf '%s' "$proven" | sed 's/[.[\*^$+?(){}|]/\\&/g')
    if ! printf '%s\n' "$body" | grep -qE "^[[:space:]]*[A-Za-z_][A-Za-z0-9_]*[[:space:]]*=[[:space:]]*${lit_re}[[:space:]]*;"; then
      problems+=("$label: the script does not define a value $proven")
      continue
    fi
    if ! pv=$(parse_hex "$proven"); then
      problems+=("$label: proven value $proven is not a hexadecimal floating literal")
      continue
    fi
    if ! found=$(header_literal "$name" "$type"); then
      problems+=("$label: not found exactly once (as '${label##*::} = LITERAL;') in $header")
      continue
    fi
    read -r type hl <<<"$found"
    hv=$(parse_hex "$hl")
    case $? in
      0) ;;
      2)
        problems+=("$label: header literal $hl has more significant digits than a $type holds, so its value is rounded")
        continue
        ;;
      *)
        problems+=("$label: header literal $hl is not a hexadecimal floating literal (write it as one so its value is exact)")
        continue
        ;;
    esac
    read -r hm he <<<"$hv"
    read -r pm pe <<<"$pv"
    if [ "$hm" -eq 0 ] || ! representable "$type" "$hm" "$he"; then
      problems+=("$label: header literal $hl is not exactly a $type value (normal or subnormal)")
      continue
    fi
    c=$(cmp_dyadic "$hm" "$he" "$pm" "$pe")
    if [ "$c" -lt 0 ]; then
      problems+=("$label: header value $hl is SMALLER than the proven $proven")
    else
      rel="equals"
      [ "$c" -gt 0 ] && rel="is weaker than (larger than)"
      notes+=("$label = $hl $rel the proven $proven")
    fi
  done < <(grep -E '^#[[:space:]]*header:' "$f")
  if [ "${#problems[@]}" -eq 0 ]; then
    if [ "${#notes[@]}" -gt 0 ]; then
      echo "PASS $base  (${notes[*]})"
    else
      echo "PASS $base"
    fi
  else
    failures=$((failures + 1))
    echo "FAIL $base: $(printf '%s; ' "${problems[@]}")"
  fi
done

# Every constant of rtri::bounds must be covered by some script.
while IFS= read -r cname; do
  [ -n "$cname" ] || continue
  if [[ $covered != *" $cname "* ]]; then
    failures=$((failures + 1))
    echo "FAIL coverage: rtri::bounds::$cname in src/rtri.hpp is not named by any '# header:' line of proofs/gappa/*.g"
  fi
done < <(printf '%s\n' "$bounds_block" |
  sed -nE 's/.*constexpr[[:space:]]+(float|double)[[:space:]]+([A-Za-z_][A-Za-z0-9_]*(<(float|double)>)?)[[:space:]]*=.*/\2/p')

if [ "$failures" -ne 0 ]; then
  echo "check.sh: $failures failure(s) in ${#scripts[@]} scripts"
  exit 1
fi
echo "check.sh: all ${#scripts[@]} scripts proven; header constants checked"
exit 0
