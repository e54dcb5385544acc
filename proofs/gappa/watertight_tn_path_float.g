# watertight_tn_path_float.g — one term U*Z of Tn = (U*Az + V*Bz) + W*Cz, float input.
#
# covers: rtri::detail::watertight_kernel (Tn), rtri::detail::wt_edge(float...);
#         proofs/05-watertight.md § 5 (Lemma P, rt for float input).
# The edge function is the exact value U (a real: its products of floats are exact in double)
# rounded once, Uh = rnd(U). The term then takes a product and at most two sums:
#     p = rnd(Uh * Z), s1 = rnd(p + o1), s2 = rnd(s1 + o2)     (o1, o2: the other terms)
# Claim: the product of the four rounding factors lies in [1 - 4u, 1 + 4u + 7u^2], u = 2^-53.
# Under FMA contraction a term takes fewer roundings (a subset of these factors).
# hypothesis: every rounded value is normal (for float input nothing under- or overflows in
# double: proofs § 5, Lemma R).
#@-Eprecision=200
@rnd = float<ieee_64, ne>;

Uh = rnd(U);
p  = rnd(Uh * Z);
s1 = rnd(p + o1);
s2 = rnd(s1 + o2);

r1 = Uh / U;
r2 = p / (Uh * Z);
r3 = s1 / (p + o1);
r4 = s2 / (s1 + o2);

{ |U| in [1b-1000, 1b1000] /\ |Uh * Z| in [1b-1000, 1b1000]
  /\ |p + o1| in [1b-1000, 1b1000] /\ |s1 + o2| in [1b-1000, 1b1000]
  -> r1 * r2 * r3 * r4 - 1 in [-4b-53, 36028797018963975b-106] }

r1 -> 1 + (Uh - U) / U                  { U <> 0 };
r2 -> 1 + (p - Uh * Z) / (Uh * Z)       { Uh * Z <> 0 };
r3 -> 1 + (s1 - (p + o1)) / (p + o1)    { p + o1 <> 0 };
r4 -> 1 + (s2 - (s1 + o2)) / (s1 + o2)  { s1 + o2 <> 0 };
