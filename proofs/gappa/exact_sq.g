# exact_sq.g — the three constants of the float filter's sum-of-squares bounds, u = 1b-53.
#
# header: rtri::bounds::exact_sq = 0x1.c000000000020p-51
# header: rtri::bounds::exact_sq_sum = 0x1.2000000000020p-49
# header: rtri::bounds::exact_sq_t = 0x1.0000000000020p-50
# covers: rtri::detail::exact_filter_float (Bd = Bu = Bv = s * (mD * exact_sq),
#         Bw = s * (mD * exact_sq_sum), Bt = s * (mb * exact_sq_t), mD = maxabs(D), mb = maxabs(b));
#         proofs/06-exact.md § 6.1.9 (the requirements and their (1 - u) counts).
# With S the exact sum of squares of the exact differences e0, e1, b, the monomial sums are
# A_d, A_u, A_v <= |D|_inf S, A_w <= 2 |D|_inf S, A_t <= |b|_inf S (Lemma Q). The computed s, mD
# and mb lose against S, |D|_inf, |b|_inf: s >= (1 - u)^7 S (two factors from the rounded
# differences, five roundings on the longest path of the sum's tree), mD = |D|_inf exactly (D is
# the float input, widened), mb >= (1 - u) |b|_inf (b is a rounded difference); each bound takes
# two more roundings. So the requirements are
#   exact_sq     >= gamma(7) / (1 - u)^9     (det, u.det, v.det: 7 roundings per monomial path),
#   exact_sq_sum >= 2 gamma(9) / (1 - u)^9   (w.det: 9),
#   exact_sq_t   >= gamma(8) / (1 - u)^10    (t.det: 8).
# A larger constant is also proven (a larger bound only certifies less), which proofs/check.sh
# accepts.
u = 1b-53;
g7 = 7 * u / (1 - 7 * u);
g8 = 8 * u / (1 - 8 * u);
g9 = 9 * u / (1 - 9 * u);
q = 1 - u;
q3 = q * q * q;
q9 = q3 * q3 * q3;
q10 = q9 * q;
exact_sq = 0x1.c000000000020p-51;
exact_sq_sum = 0x1.2000000000020p-49;
exact_sq_t = 0x1.0000000000020p-50;

{ exact_sq - g7 / q9 >= 0 /\ exact_sq_sum - 2 * g9 / q9 >= 0 /\ exact_sq_t - g8 / q10 >= 0 }
