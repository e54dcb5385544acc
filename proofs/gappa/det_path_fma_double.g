# det_path_fma_double.g — the det monomial path of det_path_double.g under FMA contraction, T = double.
#
# covers: rtri::detail::solve (det) compiled with -ffp-contract=fast on a machine with FMA;
#         proofs/03-fast-mode.md § 2 (contraction never adds a rounding to a monomial's path).
# One contraction pattern the compiler may choose for det = (e0x*Px + e0y*Py) + e0z*Pz:
#     Px = fl(fma(Dy, E1z, -q))     (P.x = Dy*E1z - Dz*E1y with the first product fused)
#     m  = fl(E0x * Px)             (the x term is the addend of the next fma)
#     s1 = fl(fma(E0y, Py, m)), d = fl(fma(E0z, Pz, s1))
# (Gappa's fma(a, b, c) is the exact a*b + c; rnd() is the fused operation's one rounding.)
# The monomial e0x*Dy*e1z then passes through 6 roundings (r1..r6); the claim is the same
# interval as without FMA, [1 - 7u, 1 + G7] with G7 = 7u + 22u^2, u = 2^-53.
# Every other pattern removes roundings from some paths and adds none (§ 2, lemma C).
# hypothesis: every rounded value is normal and finite (1b-1021 <= |x_i| <= 0x1.fffffffffffffp1023).
#@-Eprecision=200
@rnd = float<ieee_64, ne>;

E0x = rnd(v1x - v0x);
E1z = rnd(v2z - v0z);
x3  = fma(Dy, E1z, -q);
Px  = rnd(x3);
m   = rnd(E0x * Px);
x5  = fma(E0y, Py, m);
s1  = rnd(x5);
x6  = fma(E0z, Pz, s1);
d   = rnd(x6);

r1 = E0x / (v1x - v0x);
r2 = E1z / (v2z - v0z);
r3 = Px / x3;
r4 = m / (E0x * Px);
r5 = s1 / x5;
r6 = d / x6;

{ |v1x - v0x| in [1b-1021, 0x1.fffffffffffffp1023] /\ |v2z - v0z| in [1b-1021, 0x1.fffffffffffffp1023]
  /\ |x3| in [1b-1021, 0x1.fffffffffffffp1023] /\ |E0x * Px| in [1b-1021, 0x1.fffffffffffffp1023]
  /\ |x5| in [1b-1021, 0x1.fffffffffffffp1023] /\ |x6| in [1b-1021, 0x1.fffffffffffffp1023]
  -> r1 * r2 * r3 * r4 * r5 * r6 - 1 in [-7b-53, 63050394783186966b-106] }

# hints: each factor is 1 + (the relative error of its rounding)
r1 -> 1 + (E0x - (v1x - v0x)) / (v1x - v0x) { v1x - v0x <> 0 };
r2 -> 1 + (E1z - (v2z - v0z)) / (v2z - v0z) { v2z - v0z <> 0 };
r3 -> 1 + (Px - x3) / x3                    { x3 <> 0 };
r4 -> 1 + (m - E0x * Px) / (E0x * Px)       { E0x * Px <> 0 };
r5 -> 1 + (s1 - x5) / x5                    { x5 <> 0 };
r6 -> 1 + (d - x6) / x6                     { x6 <> 0 };
