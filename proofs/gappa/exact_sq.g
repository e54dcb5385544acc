# exact_sq.g — the three constants of the float filter's sum-of-squares bounds, u = 1b-53.
#
# header: rtri::bounds::exact_sq = 0x1.c000000000020p-51
# header: rtri::bounds::exact_sq_sum = 0x1.2000000000020p-49
# header: rtri::bounds::exact_sq_t = 0x1.0000000000020p-50
# covers: rtri::detail::exact_kernel_float (Bd = Bu = Bv = s * (nD * exact_sq),
#         Bw = s * (nD * exact_sq_sum), Bt = s * (sqrt(s) * exact_sq_t));
#         proofs/06-exact.md § 6.1.9 (the requirements and their (1 - u) counts).
# With S the exact sum of squares of the exact differences e0, e1, b and N = |D|_2, the monomial
# sums are A_d, A_u, A_v <= N S, A_w <= 2 N S, A_t <= sqrt(S) S (Lemma Q). The computed s, nD and
# r = fl(sqrt(s)) lose against S, N, sqrt(S): s >= (1 - u)^7 S (two factors from the rounded
# differences, five roundings on the longest path of the sum's tree), nD >= (1 - u)^3 N (three
# roundings in D.D, half of them through the root, and the root's own), r >= (1 - u)^5 sqrt(S);
# each bound takes two more roundings. So the requirements are
#   exact_sq     >= gamma(7) / (1 - u)^12    (det, u.det, v.det: 7 roundings per monomial path),
#   exact_sq_sum >= 2 gamma(9) / (1 - u)^12  (w.det: 9),
#   exact_sq_t   >= gamma(8) / (1 - u)^14    (t.det: 8).
# A larger constant is also proven (a larger bound only certifies less), which proofs/check.sh
# accepts.
u = 1b-53;
g7 = 7 * u / (1 - 7 * u);
g8 = 8 * u / (1 - 8 * u);
g9 = 9 * u / (1 - 9 * u);
q = 1 - u;
q4 = q * q * q * q;
q12 = q4 * q4 * q4;
q14 = q12 * q * q;
exact_sq = 0x1.c000000000020p-51;
exact_sq_sum = 0x1.2000000000020p-49;
exact_sq_t = 0x1.0000000000020p-50;

{ exact_sq - g7 / q12 >= 0 /\ exact_sq_sum - 2 * g9 / q12 >= 0 /\ exact_sq_t - g8 / q14 >= 0 }
