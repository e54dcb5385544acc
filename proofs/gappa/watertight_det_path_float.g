# watertight_det_path_float.g — one term U of det = (U + V) + W, float input.
#
# covers: rtri::detail::watertight_kernel (det), rtri::detail::wt_edge(float...);
#         proofs/05-watertight.md § 5 (Lemma P, rd for float input).
# Uh = rnd(U) (the exact edge function rounded once), then at most two sums:
#     s1 = rnd(Uh + o1), s2 = rnd(s1 + o2)
# Claim: the product of the three factors lies in [1 - 3u, 1 + 3u + 4u^2], u = 2^-53.
# (det sums terms of one sign, so the bound per term is a bound relative to det itself.)
# hypothesis: every rounded value is normal.
#@-Eprecision=200
@rnd = float<ieee_64, ne>;

Uh = rnd(U);
s1 = rnd(Uh + o1);
s2 = rnd(s1 + o2);

r1 = Uh / U;
r2 = s1 / (Uh + o1);
r3 = s2 / (s1 + o2);

{ |U| in [1b-1000, 1b1000] /\ |Uh + o1| in [1b-1000, 1b1000] /\ |s1 + o2| in [1b-1000, 1b1000]
  -> r1 * r2 * r3 - 1 in [-3b-53, 27021597764222980b-106] }

r1 -> 1 + (Uh - U) / U                  { U <> 0 };
r2 -> 1 + (s1 - (Uh + o1)) / (Uh + o1)  { Uh + o1 <> 0 };
r3 -> 1 + (s2 - (s1 + o2)) / (s1 + o2)  { s1 + o2 <> 0 };
