# exact_filter_slack.g — the relative slack that lets exact mode's double filter leave out its
# underflow term (proofs/06-exact.md § 6.1.7, "Evaluation: when tiny is left out").
#
# header: rtri::bounds::exact_filter = 0x1.8000000000010p-48
# header: rtri::bounds::exact_filter_sum = 0x1.e000000000010p-48
# covers: rtri::detail::exact_kernel_double's no_tiny case. With Pi the product of the computed
# max-norms (Pi_d for det, u.det, v.det) and every product normal, fl(c * M) >= c (1 - u)^3 Pi,
# while gamma(7) A <= 6 gamma(7) Pi / (1 - u)^2 (§ 6.1.3). The margin over the rounding error
# must be at least 5u Pi, so that 5u Pi > 2^-904 covers the underflow part (< 2^-972).
# For the sums (Bw, Bgmin, Bgmax) the count is 6 gamma(9) / (1 - u)^8 against c_s (1 - u)^5
# (two additions of non-negative terms, the product with c_s, the max-norm products).
u = 1b-53;
g7 = 7 * u / (1 - 7 * u);
g9 = 9 * u / (1 - 9 * u);
exact_filter = 0x1.8000000000010p-48;
exact_filter_sum = 0x1.e000000000010p-48;

{ exact_filter * (1 - u) * (1 - u) * (1 - u) - 6 * g7 / ((1 - u) * (1 - u)) - 5 * u >= 0
  /\ exact_filter_sum * (1 - u) * (1 - u) * (1 - u) * (1 - u) * (1 - u)
       - 6 * g9 / ((1 - u) * (1 - u) * (1 - u) * (1 - u) * (1 - u) * (1 - u) * (1 - u) * (1 - u)) - 5 * u >= 0 }
