# exact_sq_lemma.g — the float filter's sum-of-squares bounds with the header constants and the
# real roundings of the code: fl(s fl(mD c)) and fl(s fl(mb c_t)) against gamma(n) times the
# bounds of Lemma Q.
#
# header: rtri::bounds::exact_sq = 0x1.c000000000020p-51
# header: rtri::bounds::exact_sq_sum = 0x1.2000000000020p-49
# header: rtri::bounds::exact_sq_t = 0x1.0000000000020p-50
# covers: rtri::detail::exact_filter_float (Bd = s * (mD * exact_sq), Bw = s * (mD * exact_sq_sum),
#         Bt = s * (mb * exact_sq_t)); proofs/06-exact.md § 6.1.9.
# Variables: S = the exact sum of squares of the exact differences e0, e1, b; N = |D|_inf, which
# the code computes exactly (mD = N); R = |b|_inf of the exact b; s, mb = the computed sum of
# squares and max-norm of the rounded b (doubles).
# Hypotheses (by hand, § 6.1.9): s / S - 1 >= -7u (s >= (1 - u)^7 S), mb / R - 1 >= -u, and the
# upper sides far below 2^-40; float-input ranges (a nonzero difference of floats is at least
# 2^-149 in magnitude and below 2^129, so S is in [2^-298, 2^263] when nonzero; S = 0, N = 0 or
# R = 0 makes the bound 0, and what it bounds is then 0 too, Lemma Q). Claims: Bd >= gamma(7) N S
# (det, u.det, v.det), Bw >= 2 gamma(9) N S (w.det), Bt >= gamma(8) R S (t.det).
#@-Eprecision=200
@rnd = float<ieee_64, ne>;

u = 1b-53;
g7 = 7 * u / (1 - 7 * u);
g8 = 8 * u / (1 - 8 * u);
g9 = 9 * u / (1 - 9 * u);
exact_sq = 0x1.c000000000020p-51;
exact_sq_sum = 0x1.2000000000020p-49;
exact_sq_t = 0x1.0000000000020p-50;
fd = rnd(N * exact_sq);
fw = rnd(N * exact_sq_sum);
ft = rnd(mb * exact_sq_t);
Bd = rnd(s * fd);
Bw = rnd(s * fw);
Bt = rnd(s * ft);

{ S in [1b-298, 1b263] /\ N in [1b-149, 1b128] /\ R in [1b-149, 1b129]
  /\ s -/ S in [-7b-53, 1b-40] /\ mb -/ R in [-1b-53, 1b-40]
  -> Bd - g7 * N * S >= 0 /\ Bw - 2 * g9 * N * S >= 0 /\ Bt - g8 * R * S >= 0 }

# hints: each bound over its target is the constant times a product of ratios, each 1 + its
# relative error
Bd - g7 * N * S -> N * S * (exact_sq * (Bd / (s * fd)) * (fd / (N * exact_sq)) * (s / S) - g7)
  { N <> 0, S <> 0, s * fd <> 0, N * exact_sq <> 0 };
Bw - 2 * g9 * N * S -> N * S * (exact_sq_sum * (Bw / (s * fw)) * (fw / (N * exact_sq_sum)) * (s / S) - 2 * g9)
  { N <> 0, S <> 0, s * fw <> 0, N * exact_sq_sum <> 0 };
Bt - g8 * R * S -> R * S * (exact_sq_t * (Bt / (s * ft)) * (ft / (mb * exact_sq_t)) * (s / S) * (mb / R) - g8)
  { R <> 0, S <> 0, s * ft <> 0, mb * exact_sq_t <> 0 };
Bd / (s * fd)                -> 1 + (Bd - s * fd) / (s * fd)                               { s * fd <> 0 };
fd / (N * exact_sq)          -> 1 + (fd - N * exact_sq) / (N * exact_sq)                   { N * exact_sq <> 0 };
Bw / (s * fw)                -> 1 + (Bw - s * fw) / (s * fw)                               { s * fw <> 0 };
fw / (N * exact_sq_sum)      -> 1 + (fw - N * exact_sq_sum) / (N * exact_sq_sum)           { N * exact_sq_sum <> 0 };
Bt / (s * ft)                -> 1 + (Bt - s * ft) / (s * ft)                               { s * ft <> 0 };
ft / (mb * exact_sq_t)       -> 1 + (ft - mb * exact_sq_t) / (mb * exact_sq_t)             { mb * exact_sq_t <> 0 };
s / S                        -> 1 + (s - S) / S                                            { S <> 0 };
mb / R                       -> 1 + (mb - R) / R                                           { R <> 0 };
