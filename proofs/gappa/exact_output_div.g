# exact_output_div.g — the slack factor 1.01 of the float output test covers the division error.
# header: rtri::bounds::exact_output_slack = 0x1.028f5c28f5c29p+0
#
# covers: rtri::detail::exact_kernel, the lambda `rounded` (E = (Bn + |q| Bd) (1.01 |inv|) + 2^-51 |q|)
#         and det_well (fl(Bd |inv|) <= 2^-10); proofs/06-exact.md § 6.3, condition (O1).
# With beta = Bd / |fl(det)| <= 2^-10 (1 + u) / (1 - u) (from det_well and |inv| >= (1 - u) / |fl(det)|),
# the exact t = n / det is within a (Bn + |q| Bd / (1 - u)^2) / ((1 - u)(1 - beta)) + (the rounding
# of q) of q, a = |inv|, and the code's E, after its six roundings and the rounding of q -/+ E, keeps
# at least c a (Bn + |q| Bd) (1 - u)^6. The |q| Bd term is the harder one: it needs
#     c (1 - u)^9 (1 - beta) >= 1,   c = the double nearest 1.01 = 0x1.028f5c28f5c29p+0.
# (Any c >= 1.00098 would do; 1.01 leaves 0.9% of slack.) u = 2^-53.
u = 1b-53;
c = 0x1.028f5c28f5c29p+0;
beta = 1b-10 * (1 + u) / (1 - u);

{ c * ((1 - u) * (1 - u) * (1 - u) * (1 - u) * (1 - u) * (1 - u) * (1 - u) * (1 - u) * (1 - u)) * (1 - beta) - 1 >= 0 }
