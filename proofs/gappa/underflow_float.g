# underflow_float.g — the underflow model of float arithmetic: a product or an fma whose exact
# result x lies in the subnormal range (or the bottom normal binade) is rounded to nearest with an
# ABSOLUTE error of at most lambda/2, lambda = 2^-149 the smallest subnormal:
#     |x| <= 2^-125  ->  |rnd(x) - x| <= 2^-150.
#
# covers: every rounded product and fma of rtri::detail::solve and rtri::detail::fast_kernel for
#         T = float, in particular those of det, of M and of the threshold
#         thr = fast_det * M + fast_det_tiny * (s1 + 2); proofs/03-fast-mode.md § fast_det_tiny
#         (the model fl(x) = x (1 + delta) + eta, |delta| <= u, |eta| <= lambda/2, delta eta = 0).
# With round_float.g (|x| >= 2^-125: relative error <= u = 2^-24, eta = 0) this covers every finite
# x, |x| <= max float: delta = 0 below 2^-125, eta = 0 above. Gappa's rounding operator
# float<ieee_32, ne> has gradual underflow (subnormals down to 2^-149), as IEEE 754 and (H0) require.
# hypothesis: |x| <= 2^-125 (x is the exact product or exact a*b + c; its operands need not be floats).
# Tight: the claim with 2^-151, or for |x| <= 2^-124, is rejected.
@rnd = float<ieee_32, ne>;

{ |x| <= 1b-125 -> rnd(x) - x in [-1b-150, 1b-150] }
