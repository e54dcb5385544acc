# underflow_sum_double.g — a sum or difference of two doubles is exact when its result is subnormal
# (or in the bottom normal binade):
#     a, b doubles, |a + b| <= 2^-1021  ->  rnd(a + b) = a + b.
#
# covers: every rounded addition and subtraction of two computed doubles in rtri::detail::solve
#         and rtri::detail::fast_kernel for T = double; proofs/03-fast-mode.md § fast_det_tiny
#         (see underflow_sum_float.g).
# hypothesis: a and b are doubles (results of rounding), |a + b| <= 2^-1021.
# Gappa 1.4.1 does not close this goal as rnd(a + b) - (a + b) in [0, 0] for binary64 (it does for
# binary32), so the claim is stated as two facts it proves: the error is a multiple of
# lambda = 2^-1074 (both a + b and its rounding are) and smaller than 2^-1100 in magnitude. A
# multiple of lambda smaller than lambda is 0 (the one step by hand). The same claim for
# |a + b| <= 2^-1020 is rejected.
#@-Eprecision=200
@rnd = float<ieee_64, ne>;

a = rnd(a0);
b = rnd(b0);

{ |a + b| <= 1b-1021
  -> rnd(a + b) - (a + b) in [-1b-1100, 1b-1100] /\ @FIX(rnd(a + b) - (a + b), -1074) }
