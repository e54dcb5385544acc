# underflow_double.g — the underflow model of double arithmetic: a product or an fma whose exact
# result x lies in the subnormal range (or the bottom normal binade) is rounded to nearest with an
# ABSOLUTE error of at most lambda/2, lambda = 2^-1074 the smallest subnormal:
#     |x| <= 2^-1021  ->  |rnd(x) - x| <= 2^-1075.
#
# covers: every rounded product and fma of rtri::detail::solve and rtri::detail::fast_kernel for
#         T = double, in particular those of det, of M and of the threshold
#         thr = fast_det * M + fast_det_tiny * (s1 + 2); proofs/03-fast-mode.md § fast_det_tiny
#         (the model fl(x) = x (1 + delta) + eta, |delta| <= u, |eta| <= lambda/2, delta eta = 0).
# With round_double.g (|x| >= 2^-1021: relative error <= u = 2^-53, eta = 0) this covers every
# finite x: delta = 0 below 2^-1021, eta = 0 above. float<ieee_64, ne> has gradual underflow.
# hypothesis: |x| <= 2^-1021 (x is the exact product or exact a*b + c).
#@-Eprecision=200
@rnd = float<ieee_64, ne>;

{ |x| <= 1b-1021 -> rnd(x) - x in [-1b-1075, 1b-1075] }
