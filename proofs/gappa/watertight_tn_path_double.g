# watertight_tn_path_double.g — one term U*Z of Tn = (U*Az + V*Bz) + W*Cz, double input.
#
# covers: rtri::detail::watertight_kernel (Tn), rtri::detail::wt_edge(double...);
#         proofs/05-watertight.md § 5 (Lemma P, rt for double input).
# The edge function Uh is Kahan's algorithm: |Uh - U| <= 2u |U| (Jeannerod, Louvet, Muller
# 2013, under hypothesis (H2) of proofs § 3); then a product and at most two sums:
#     p = rnd(Uh * Z), s1 = rnd(p + o1), s2 = rnd(s1 + o2)
# Claim: the product of the four factors lies in [1 - 5u, 1 + 5u + 10u^2], u = 2^-53.
# hypothesis: every rounded value is normal.
#@-Eprecision=200
@rnd = float<ieee_64, ne>;

p  = rnd(Uh * Z);
s1 = rnd(p + o1);
s2 = rnd(s1 + o2);

r1 = Uh / U;
r2 = p / (Uh * Z);
r3 = s1 / (p + o1);
r4 = s2 / (s1 + o2);

{ |U| in [1b-1000, 1b1000] /\ Uh -/ U in [-2b-53, 2b-53] /\ |Uh * Z| in [1b-1000, 1b1000]
  /\ |p + o1| in [1b-1000, 1b1000] /\ |s1 + o2| in [1b-1000, 1b1000]
  -> r1 * r2 * r3 * r4 - 1 in [-5b-53, 45035996273704970b-106] }

r1 -> 1 + (Uh - U) / U                  { U <> 0 };
r2 -> 1 + (p - Uh * Z) / (Uh * Z)       { Uh * Z <> 0 };
r3 -> 1 + (s1 - (p + o1)) / (p + o1)    { p + o1 <> 0 };
r4 -> 1 + (s2 - (s1 + o2)) / (s1 + o2)  { s1 + o2 <> 0 };
