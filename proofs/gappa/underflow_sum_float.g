# underflow_sum_float.g — a sum or difference of two floats is exact when its result is subnormal
# (or in the bottom normal binade):
#     a, b floats, |a + b| <= 2^-125  ->  rnd(a + b) = a + b.
#
# covers: every rounded addition and subtraction of two computed floats in rtri::detail::solve
#         and rtri::detail::fast_kernel for T = float (the edge differences, the unfused cross
#         subtractions, the dot additions, s1 = (|e0.x| + |e0.y|) + |e0.z|, s1 + 2 and the
#         threshold's last addition); proofs/03-fast-mode.md § fast_det_tiny: such an operation has
#         no absolute error term, so fl(a + b) = (a + b)(1 + delta), |delta| <= u, for every finite
#         result (with round_float.g above 2^-125). (An fma is not such a sum: see underflow_float.g.)
# hypothesis: a and b are floats (results of rounding), |a + b| <= 2^-125.
# Tight: the same claim for |a + b| <= 2^-124 is rejected.
@rnd = float<ieee_32, ne>;

a = rnd(a0);
b = rnd(b0);

{ |a + b| <= 1b-125 -> rnd(a + b) - (a + b) in [0, 0] }
