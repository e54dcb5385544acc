# exact_output_q.g — the term 2^-51 |q| of the float output test covers the two roundings of
# header: rtri::bounds::exact_output_rel = 0x1p-51
# q = fl(n * fl(1 / det)) and the rounding of q -/+ E in double.
#
# covers: rtri::detail::exact_kernel, the lambda `rounded` (u2 = 0x1p-51);
#         proofs/06-exact.md § 6.3, condition (O2).
# q = (n / det_hat)(1 + d1)(1 + d2), so |q - n / det_hat| <= |q| (2u + u^2) / (1 - u)^2; the check
# needs fl(q - E) <= t <= fl(q + E), which costs u (|q| + E) more; E itself is rounded once after
# adding u2 |q| (exact: a power of two times a normal double), and the inequality is used after
# one more factor (1 - u). Condition: u2 (1 - u)^2 >= (2u + u^2) / (1 - u)^2 + u, u = 2^-53.
# (u2 = 4u; about 3u would do.)
u = 1b-53;
u2 = 0x1p-51;

{ u2 * (1 - u) * (1 - u) - ((2 * u + u * u) / ((1 - u) * (1 - u)) + u) >= 0 }
