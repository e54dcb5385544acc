# round_double.g — the standard model of double arithmetic: one rounding to nearest (ties to even)
# multiplies the exact result by (1 + delta) with |delta| <= u = 1b-53, when the result is normal.
#
# covers: every rounded operation (+, -, *, /, and fma) of rtri::detail::solve and
#         rtri::detail::fast_kernel for T = double; proofs/03-fast-mode.md § 1 (standard model).
# hypothesis: 1b-1021 <= |x| <= 0x1.fffffffffffffp1023 (no underflow, no overflow). An fma rounds the exact
#         a*b + c once, so it is this claim for x = a*b + c.
#         Gappa's theorem needs |x| >= 1b-1021, twice the smallest normal; the bottom normal binade
#         is covered by hand in proofs/03-fast-mode.md § 1.
@rnd = float<ieee_64, ne>;

{ |x| in [1b-1021, 0x1.fffffffffffffp1023] -> rnd(x) -/ x in [-1b-53, 1b-53] }
