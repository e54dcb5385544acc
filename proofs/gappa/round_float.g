# round_float.g — the standard model of float arithmetic: one rounding to nearest (ties to even)
# multiplies the exact result by (1 + delta) with |delta| <= u = 1b-24, when the result is normal.
#
# covers: every rounded operation (+, -, *, /, and fma) of rtri::detail::solve and
#         rtri::detail::fast_kernel for T = float; proofs/03-fast-mode.md § 1 (standard model).
# hypothesis: 1b-125 <= |x| <= 0x1.fffffep127 (no underflow, no overflow). An fma rounds the exact
#         a*b + c once, so it is this claim for x = a*b + c.
#         Gappa's theorem needs |x| >= 1b-125, twice the smallest normal; the bottom normal binade
#         is covered by hand in proofs/03-fast-mode.md § 1.
@rnd = float<ieee_32, ne>;

{ |x| in [1b-125, 0x1.fffffep127] -> rnd(x) -/ x in [-1b-24, 1b-24] }
