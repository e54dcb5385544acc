# det_path_float.g — 7 stacked roundings: the path of one monomial of det through fast mode, T = float.
#
# covers: rtri::detail::solve (det = dot(e0, cross(D, e1))), no FMA contraction;
#         proofs/03-fast-mode.md § 2 (monomial lemma), used by § 3 (lemma fast_det) and § 4.
# The monomial e0.x * D.y * e1.z of det = e0 . (D x e1) is computed along
#     E0x = fl(v1x - v0x), E1z = fl(v2z - v0z)          (the two edge subtractions)
#     p = fl(Dy * E1z), Px = fl(p - q)                   (cross product; q = fl(Dz * E1y))
#     m = fl(E0x * Px), s1 = fl(m + o1), d = fl(s1 + o2) (dot; o1, o2 = the other two terms)
# and each rounding multiplies it by r_i = fl(x_i) / x_i. Claim: the product of the seven
# factors lies in [1 - 7u, 1 + G7], G7 = 7u + 22u^2 <= gamma(7) (gamma7_float.g), u = 2^-24.
# Every monomial of det, N_u, N_v and M passes through at most as many roundings of these
# kinds (§ 2, table); N_t needs eight (nt_path_float.g).
# hypothesis: every rounded value is normal and finite (1b-125 <= |x_i| <= 0x1.fffffep127).
@rnd = float<ieee_32, ne>;

E0x = rnd(v1x - v0x);
E1z = rnd(v2z - v0z);
p   = rnd(Dy * E1z);
Px  = rnd(p - q);
m   = rnd(E0x * Px);
s1  = rnd(m + o1);
d   = rnd(s1 + o2);

r1 = E0x / (v1x - v0x);
r2 = E1z / (v2z - v0z);
r3 = p / (Dy * E1z);
r4 = Px / (p - q);
r5 = m / (E0x * Px);
r6 = s1 / (m + o1);
r7 = d / (s1 + o2);

{ |v1x - v0x| in [1b-125, 0x1.fffffep127] /\ |v2z - v0z| in [1b-125, 0x1.fffffep127]
  /\ |Dy * E1z| in [1b-125, 0x1.fffffep127] /\ |p - q| in [1b-125, 0x1.fffffep127]
  /\ |E0x * Px| in [1b-125, 0x1.fffffep127] /\ |m + o1| in [1b-125, 0x1.fffffep127]
  /\ |s1 + o2| in [1b-125, 0x1.fffffep127]
  -> r1 * r2 * r3 * r4 * r5 * r6 * r7 - 1 in [-7b-24, 117440534b-48] }

# hints: each factor is 1 + (the relative error of its rounding)
r1 -> 1 + (E0x - (v1x - v0x)) / (v1x - v0x) { v1x - v0x <> 0 };
r2 -> 1 + (E1z - (v2z - v0z)) / (v2z - v0z) { v2z - v0z <> 0 };
r3 -> 1 + (p - Dy * E1z) / (Dy * E1z)       { Dy * E1z <> 0 };
r4 -> 1 + (Px - (p - q)) / (p - q)          { p - q <> 0 };
r5 -> 1 + (m - E0x * Px) / (E0x * Px)       { E0x * Px <> 0 };
r6 -> 1 + (s1 - (m + o1)) / (m + o1)        { m + o1 <> 0 };
r7 -> 1 + (d - (s1 + o2)) / (s1 + o2)       { s1 + o2 <> 0 };
