# exact_nt_path.g — 8 stacked roundings of an N_t monomial in the double filter, float input, with
# no range hypothesis on any rounded value: the lattice argument (no underflow) is proven here
# from the inputs being floats.
#
# covers: rtri::detail::exact_kernel calling rtri::detail::solve with W = double on float input
#         (nt = e1 . (b x e0)); proofs/06-exact.md § 6.1.1-6.1.2 (lattice lemma, rounding count).
# The monomial e1.x * b.y * e0.z passes through
#     E1x = fl(v2x - v0x), By = fl(Sy - v0y), E0z = fl(v1z - v0z)   (the three differences)
#     p = fl(By * E0z), Qx = fl(p - q)                               (Q = b x e0; q = fl(Bz * E0y))
#     m = fl(E1x * Qx), s1 = fl(m + o1), n = fl(s1 + o2)             (dot with e1)
# Hypotheses: the inputs are floats (@FIX(x, -149), |x| <= 0x1.fffffep127); the other operands
# have the same form (q: a rounded product of two rounded differences, on the lattice 2^-298 Z,
# |q| <= 2^258; o1, o2: rounded products like m, on 2^-447 Z, |o_i| <= 2^388); every exact
# argument of a rounding on this path is non-zero (a zero argument is rounded exactly, and its
# factor is 1: a path with fewer roundings; on the lattice 2^-1074 Z, non-zero means
# |x| >= 2^-1074). Gappa derives that each argument lies on 2^-149k Z, hence
# |x| >= 2^-149k >= 2^-447, far inside the normal range, so no rounding on the path underflows. (Gappa's formats do not model overflow; exact_range.g
# proves every value stays below 2^519.) Claim: the product of the eight
# factors lies in [1 - 8u, 1 + G8], G8 = 8u + 29u^2 <= gamma(8) (gamma8_double.g), u = 2^-53.
# Paths of det, N_u, N_v monomials are this path with one difference fewer.
#@-Eprecision=200
@rnd = float<ieee_64, ne>;

E1x = rnd(v2x - v0x);
By  = rnd(Sy - v0y);
E0z = rnd(v1z - v0z);
p   = rnd(By * E0z);
Qx  = rnd(p - q);
m   = rnd(E1x * Qx);
s1  = rnd(m + o1);
n   = rnd(s1 + o2);

r1 = E1x / (v2x - v0x);
r2 = By / (Sy - v0y);
r3 = E0z / (v1z - v0z);
r4 = p / (By * E0z);
r5 = Qx / (p - q);
r6 = m / (E1x * Qx);
r7 = s1 / (m + o1);
r8 = n / (s1 + o2);

{ @FIX(v0x, -149) /\ @FIX(v2x, -149) /\ @FIX(v0y, -149) /\ @FIX(Sy, -149) /\ @FIX(v0z, -149) /\ @FIX(v1z, -149)
  /\ |v0x| <= 0x1.fffffep127 /\ |v2x| <= 0x1.fffffep127 /\ |v0y| <= 0x1.fffffep127 /\ |Sy| <= 0x1.fffffep127
  /\ |v0z| <= 0x1.fffffep127 /\ |v1z| <= 0x1.fffffep127
  /\ @FIX(q, -298) /\ |q| <= 1b258 /\ @FIX(o1, -447) /\ |o1| <= 1b388 /\ @FIX(o2, -447) /\ |o2| <= 1b388
  /\ (v2x - v0x >= 1b-1074 \/ v2x - v0x <= -1b-1074) /\ (Sy - v0y >= 1b-1074 \/ Sy - v0y <= -1b-1074)
  /\ (v1z - v0z >= 1b-1074 \/ v1z - v0z <= -1b-1074) /\ (p - q >= 1b-1074 \/ p - q <= -1b-1074)
  /\ (m + o1 >= 1b-1074 \/ m + o1 <= -1b-1074) /\ (s1 + o2 >= 1b-1074 \/ s1 + o2 <= -1b-1074)
  -> r1 * r2 * r3 * r4 * r5 * r6 * r7 * r8 - 1 in [-8b-53, 72057594037927965b-106] }

# hints: each factor is 1 + (the relative error of its rounding)
r1 -> 1 + (E1x - (v2x - v0x)) / (v2x - v0x) { v2x - v0x <> 0 };
r2 -> 1 + (By - (Sy - v0y)) / (Sy - v0y)    { Sy - v0y <> 0 };
r3 -> 1 + (E0z - (v1z - v0z)) / (v1z - v0z) { v1z - v0z <> 0 };
r4 -> 1 + (p - By * E0z) / (By * E0z)       { By * E0z <> 0 };
r5 -> 1 + (Qx - (p - q)) / (p - q)          { p - q <> 0 };
r6 -> 1 + (m - E1x * Qx) / (E1x * Qx)       { E1x * Qx <> 0 };
r7 -> 1 + (s1 - (m + o1)) / (m + o1)        { m + o1 <> 0 };
r8 -> 1 + (n - (s1 + o2)) / (s1 + o2)       { s1 + o2 <> 0 };
