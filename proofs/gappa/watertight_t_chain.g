# watertight_t_chain.g — t = rnd(Tn * rnd(1 / rnd(det * Dz))) against Tn / (det * Dz).
#
# covers: rtri::detail::watertight_kernel (den, q, t), float and double input (the arithmetic
#         is double for both); proofs/05-watertight.md § 5 (Lemma P, g3).
# Claim: t / (Tn / (det * Dz)) - 1 lies in [-3u, 3u + 5u^2], u = 2^-53.
# hypothesis: every rounded value is normal.
#@-Eprecision=200
@rnd = float<ieee_64, ne>;

den = rnd(det * Dz);
q   = rnd(1 / den);
t   = rnd(Tn * q);

f = t / (Tn / (det * Dz));

e1 = t / (Tn * q);
e2 = q * den;
e3 = den / (det * Dz);

{ |det| in [1b-1000, 1b1000] /\ |Dz| in [1b-1000, 1b1000] /\ |det * Dz| in [1b-1000, 1b1000]
  /\ |Tn| in [1b-1000, 1b1000] /\ |Tn * q| in [1b-1000, 1b1000]
  -> f - 1 in [-3b-53, 27021597764222981b-106] }

f  -> e1 * e2 / e3                            { Tn <> 0, det * Dz <> 0, e3 <> 0 };
e1 -> 1 + (t - Tn * q) / (Tn * q)             { Tn * q <> 0 };
e2 -> 1 + (q - 1 / den) / (1 / den)           { den <> 0 };
e3 -> 1 + (den - det * Dz) / (det * Dz)       { det * Dz <> 0 };
