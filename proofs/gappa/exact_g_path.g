# exact_g_path.g — 9 stacked roundings: a det monomial through tmin * det and nt - tmin * det in
# the double filter, float input.
#
# covers: rtri::detail::exact_kernel, gmin = k.nt - lo_t * k.det (and gmax = hi_t * k.det - k.nt,
#         the same path), the longest path behind rtri::bounds::exact_filter_sum (nw = (det - nu)
#         - nv has 9 roundings at most as well); proofs/06-exact.md § 6.1.1-6.1.2, § 6.1.5.
# The monomial tmin * e0.x * D.y * e1.z passes through
#     E0x = fl(v1x - v0x), E1z = fl(v2z - v0z)           (differences; D is exact)
#     p = fl(Dy * E1z), Px = fl(p - q)                   (P = D x e1; q = fl(Dz * E1y))
#     m = fl(E0x * Px), s1 = fl(m + o1), d = fl(s1 + o2) (det = e0 . P)
#     w = fl(tmin * d), g = fl(nt - w)                   (the interval test)
# Hypotheses: the lattice lemma L2 of proofs/06-exact.md (by hand there; its instance on the N_t
# path is machine-checked from @FIX inputs by exact_nt_path.g, which is too slow for Coq here):
# every non-zero exact argument of a rounding of degree k is at least 2^-149k in magnitude, and
# the other operands are bounded as the values of the same form (q <= 2^258, o1, o2 <= 2^388,
# nt <= 2^390; exact_range.g). A zero argument is rounded exactly (factor 1, a shorter path).
# Claim: |product of the nine factors - 1| <= gamma(9) = 9u / (1 - 9u), u = 2^-53.
#@-Eprecision=200
@rnd = float<ieee_64, ne>;

u   = 1b-53;
E0x = rnd(v1x - v0x);
E1z = rnd(v2z - v0z);
p   = rnd(Dy * E1z);
Px  = rnd(p - q);
m   = rnd(E0x * Px);
s1  = rnd(m + o1);
d   = rnd(s1 + o2);
w   = rnd(tmin * d);
g   = rnd(nt - w);

r1 = E0x / (v1x - v0x);
r2 = E1z / (v2z - v0z);
r3 = p / (Dy * E1z);
r4 = Px / (p - q);
r5 = m / (E0x * Px);
r6 = s1 / (m + o1);
r7 = d / (s1 + o2);
r8 = w / (tmin * d);
r9 = g / (nt - w);

{ |v1x - v0x| in [1b-149, 1b129] /\ |v2z - v0z| in [1b-149, 1b129] /\ |Dy| in [1b-149, 1b128] /\ |tmin| in [1b-149, 1b128]
  /\ |Dy * E1z| >= 1b-298 /\ |q| <= 1b258 /\ |p - q| >= 1b-298
  /\ |E0x * Px| >= 1b-447 /\ |o1| <= 1b388 /\ |m + o1| >= 1b-447 /\ |o2| <= 1b388 /\ |s1 + o2| >= 1b-447
  /\ |tmin * d| >= 1b-596 /\ |nt| <= 1b390 /\ |nt - w| >= 1b-596
  -> |r1 * r2 * r3 * r4 * r5 * r6 * r7 * r8 * r9 - 1| - 9 * u / (1 - 9 * u) <= 0 }

# hints: each factor is 1 + (the relative error of its rounding)
r1 -> 1 + (E0x - (v1x - v0x)) / (v1x - v0x) { v1x - v0x <> 0 };
r2 -> 1 + (E1z - (v2z - v0z)) / (v2z - v0z) { v2z - v0z <> 0 };
r3 -> 1 + (p - Dy * E1z) / (Dy * E1z)       { Dy * E1z <> 0 };
r4 -> 1 + (Px - (p - q)) / (p - q)          { p - q <> 0 };
r5 -> 1 + (m - E0x * Px) / (E0x * Px)       { E0x * Px <> 0 };
r6 -> 1 + (s1 - (m + o1)) / (m + o1)        { m + o1 <> 0 };
r7 -> 1 + (d - (s1 + o2)) / (s1 + o2)       { s1 + o2 <> 0 };
r8 -> 1 + (w - tmin * d) / (tmin * d)       { tmin * d <> 0 };
r9 -> 1 + (g - (nt - w)) / (nt - w)         { nt - w <> 0 };
