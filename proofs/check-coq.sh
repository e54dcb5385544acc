#!/usr/bin/env bash
# proofs/check-coq.sh — the longer, optional check: Coq certificates for every Gappa proof.
#
# Usage: proofs/check-coq.sh <repo-root> [work-dir]
#
# For each proofs/gappa/*.g: `gappa -Bcoq` writes a Coq proof script of the same goal, and coqc
# checks it against the Gappa support library (Debian: apt-get install coq libcoq-gappa).
# Gappa emits each rewriting hint of a script as a section Hypothesis (an algebraic identity it
# checked itself, under the hint's side conditions); this script turns every such Hypothesis
# into a Lemma proved in Coq by `field` (side conditions from the hint's preconditions), so the
# certificate depends on no unproven assumption. Prints one line per script; exit 0 only when
# every certificate compiles. work-dir (default: a fresh temporary directory, removed at the end)
# receives the .v files.
set -u

if [ "$#" -lt 1 ] || [ "$#" -gt 2 ]; then
  echo "usage: proofs/check-coq.sh <repo-root> [work-dir]" >&2
  exit 2
fi
root=$1
for tool in gappa coqc; do
  if ! command -v "$tool" >/dev/null 2>&1; then
    echo "check-coq.sh: FAIL: $tool is not installed (Debian: apt-get install gappa coq libcoq-gappa)" >&2
    exit 2
  fi
done
if [ "$#" -eq 2 ]; then
  work=$2
  mkdir -p "$work"
else
  work=$(mktemp -d /tmp/rtri-coq.XXXXXX)
  trap 'rm -rf "$work"' EXIT
fi

shopt -s nullglob
scripts=("$root"/proofs/gappa/*.g)
if [ "${#scripts[@]}" -eq 0 ]; then
  echo "check-coq.sh: FAIL: no Gappa scripts in $root/proofs/gappa" >&2
  exit 1
fi

# Tactics that discharge Gappa's rewriting hints: the identity by `field`, its side conditions
# (denominators <> 0) from the hint's preconditions or, for a constant, from its mantissa.
read -r -d '' prelude <<'EOF'
Require Import Coq.Reals.Reals.
From Flocq Require Import Core.
Ltac rtri_nz := match goal with
  | |- (float2R _ <> 0)%R => unfold float2R; apply F2R_neq_0; simpl; discriminate
  | H : (?x <> 0)%R |- (?y <> 0)%R =>
      first [ exact H | (let Z := fresh in intro Z; apply H; rewrite Z; ring) ]
  end.
Ltac rtri_hint := intros; unfold Float1 in *; field; repeat split; rtri_nz.
EOF

failures=0
for f in "${scripts[@]}"; do
  b=$(basename "$f" .g)
  v="$work/$b.v"
  if ! gappa -Bcoq "$f" >"$work/$b.raw" 2>"$work/$b.gappa.log"; then
    failures=$((failures + 1))
    echo "FAIL $b.g: gappa -Bcoq: $(tr '\n' ' ' <"$work/$b.gappa.log" | cut -c1-300)"
    continue
  fi
  hints=$(grep -c '^Hypothesis ' "$work/$b.raw")
  {
    head -n 1 "$work/$b.raw"  # Require Import Gappa.Gappa_library.
    printf '%s\n' "$prelude"
    tail -n +2 "$work/$b.raw" |
      sed -E 's/^Hypothesis (a[0-9]+) : (.*)\.$/Lemma \1 : \2.\nProof. rtri_hint. Qed./'
  } >"$v"
  if grep -q '^Hypothesis ' "$v"; then
    failures=$((failures + 1))
    echo "FAIL $b.g: an unconverted Hypothesis remains in $v"
    continue
  fi
  if (cd "$work" && coqc -q "$b.v") >"$work/$b.coq.log" 2>&1; then
    echo "PASS $b.g  (Coq certificate checked; $hints rewriting hint(s) proved by field)"
  else
    failures=$((failures + 1))
    echo "FAIL $b.g: coqc: $(tr '\n' ' ' <"$work/$b.coq.log" | cut -c1-400)"
  fi
done
if [ "$failures" -ne 0 ]; then
  echo "check-coq.sh: $failures failure(s) in ${#scripts[@]} scripts"
  exit 1
fi
echo "check-coq.sh: all ${#scripts[@]} Coq certificates checked"
exit 0
