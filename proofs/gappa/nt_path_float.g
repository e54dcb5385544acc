# nt_path_float.g — 8 stacked roundings: the path of one monomial of N_t = e1 . (b x e0), T = float.
#
# covers: rtri::detail::solve (nt = dot(e1, cross(b, e0))), no FMA contraction;
#         proofs/03-fast-mode.md § 2 (N_t needs gamma(8), not gamma(7)) and § 4 (E_t).
# The monomial e1.x * b.y * e0.z passes through three rounded differences, not two:
#     E1x = fl(v2x - v0x), By = fl(Sy - v0y), E0z = fl(v1z - v0z)
#     p = fl(By * E0z), Qx = fl(p - q)                   (Q = b x e0; q = fl(Bz * E0y))
#     m = fl(E1x * Qx), s1 = fl(m + o1), n = fl(s1 + o2) (dot with e1)
# Claim: the product of the eight factors lies in [1 - 8u, 1 + G8], G8 = 8u + 29u^2 <= gamma(8)
# (gamma8_float.g), u = 2^-24. With FMA contraction the path is shorter (det_path_fma_float.g).
# hypothesis: every rounded value is normal and finite (1b-125 <= |x_i| <= 0x1.fffffep127).
@rnd = float<ieee_32, ne>;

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

{ |v2x - v0x| in [1b-125, 0x1.fffffep127] /\ |Sy - v0y| in [1b-125, 0x1.fffffep127] /\ |v1z - v0z| in [1b-125, 0x1.fffffep127]
  /\ |By * E0z| in [1b-125, 0x1.fffffep127] /\ |p - q| in [1b-125, 0x1.fffffep127]
  /\ |E1x * Qx| in [1b-125, 0x1.fffffep127] /\ |m + o1| in [1b-125, 0x1.fffffep127]
  /\ |s1 + o2| in [1b-125, 0x1.fffffep127]
  -> r1 * r2 * r3 * r4 * r5 * r6 * r7 * r8 - 1 in [-8b-24, 134217757b-48] }

# hints: each factor is 1 + (the relative error of its rounding)
r1 -> 1 + (E1x - (v2x - v0x)) / (v2x - v0x) { v2x - v0x <> 0 };
r2 -> 1 + (By - (Sy - v0y)) / (Sy - v0y)    { Sy - v0y <> 0 };
r3 -> 1 + (E0z - (v1z - v0z)) / (v1z - v0z) { v1z - v0z <> 0 };
r4 -> 1 + (p - By * E0z) / (By * E0z)       { By * E0z <> 0 };
r5 -> 1 + (Qx - (p - q)) / (p - q)          { p - q <> 0 };
r6 -> 1 + (m - E1x * Qx) / (E1x * Qx)       { E1x * Qx <> 0 };
r7 -> 1 + (s1 - (m + o1)) / (m + o1)        { m + o1 <> 0 };
r8 -> 1 + (n - (s1 + o2)) / (s1 + o2)       { s1 + o2 <> 0 };
