# watertight_det_path_double.g — one term U of det = (U + V) + W, double input.
#
# covers: rtri::detail::watertight_kernel (det), rtri::detail::wt_edge(double...);
#         proofs/05-watertight.md § 5 (Lemma P, rd for double input).
# Uh is Kahan's algorithm, |Uh - U| <= 2u |U| (hypothesis (H2)); then at most two sums.
# Claim: the product of the factors lies in [1 - 4u, 1 + 4u + 6u^2], u = 2^-53.
# hypothesis: every rounded value is normal.
#@-Eprecision=200
@rnd = float<ieee_64, ne>;

s1 = rnd(Uh + o1);
s2 = rnd(s1 + o2);

r1 = Uh / U;
r2 = s1 / (Uh + o1);
r3 = s2 / (s1 + o2);

{ |U| in [1b-1000, 1b1000] /\ Uh -/ U in [-2b-53, 2b-53]
  /\ |Uh + o1| in [1b-1000, 1b1000] /\ |s1 + o2| in [1b-1000, 1b1000]
  -> r1 * r2 * r3 - 1 in [-4b-53, 36028797018963974b-106] }

r1 -> 1 + (Uh - U) / U                  { U <> 0 };
r2 -> 1 + (s1 - (Uh + o1)) / (Uh + o1)  { Uh + o1 <> 0 };
r3 -> 1 + (s2 - (s1 + o2)) / (s1 + o2)  { s1 + o2 <> 0 };
