# watertight_e_eval.g — the bound E = rnd(c * mz) * rnd(q * det), added to t by one fma (so this
# product is not rounded), is at least (1 - 5u) c mz / Dz, q = rnd(1 / rnd(det * Dz)).
#
# covers: rtri::detail::watertight_kernel (cm = watertight_t * max|Z|, qd = |q * det|,
#         t_hi = fma(cm, qd, t), t_lo = fma(-cm, qd, t)), float and double input;
#         proofs/05-watertight.md § 5.5 (Lemma E).
# Magnitudes only: det, Dz, mz, c > 0 (the kernel takes |q * det|; negation is exact).
# hypothesis: every rounded value is normal.
#@-Eprecision=200
@rnd = float<ieee_64, ne>;

den = rnd(det * Dz);
q   = rnd(1 / den);
qd  = rnd(q * det);
cm  = rnd(c * mz);
E   = cm * qd;

f = E / (c * mz / Dz);

e2 = cm / (c * mz);
e3 = qd / (q * det);
e4 = q * den;
e5 = den / (det * Dz);

{ det in [1b-1000, 1b1000] /\ Dz in [1b-1000, 1b1000] /\ det * Dz in [1b-1000, 1b1000]
  /\ c in [1b-60, 1b-40] /\ mz in [1b-900, 1b900] /\ c * mz in [1b-1000, 1b1000]
  /\ q * det in [1b-1000, 1b1000]
  -> f - (1 - 5b-53) >= 0 }

f  -> e2 * e3 * e4 / e5                       { c * mz <> 0, Dz <> 0, e5 <> 0 };
e2 -> 1 + (cm - c * mz) / (c * mz)            { c * mz <> 0 };
e3 -> 1 + (qd - q * det) / (q * det)          { q * det <> 0 };
e4 -> 1 + (q - 1 / den) / (1 / den)           { den <> 0 };
e5 -> 1 + (den - det * Dz) / (det * Dz)       { det * Dz <> 0 };
