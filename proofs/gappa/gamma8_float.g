# gamma8_float.g — the dyadic path bound G8 is at most gamma(8) = 8u / (1 - 8u), u = 1b-24, T = float.
#
# covers: the constant gamma(8) of the error bands (proofs/03-fast-mode.md § 1 and § 4; the
#         property suite's tests/property/bands.hpp computes gamma(n) exactly as a rational).
# nt_path_float.g proves that 8 stacked roundings stay within [1 - 8u, 1 + G8]; this script proves
# G8 <= gamma(8), so |(product of 8 factors) - 1| <= gamma(8) (lemma G of § 1). The lower
# side, 8u <= gamma(8), is immediate.
u = 1b-24;
G = 134217757b-48;

{ 8 * u / (1 - 8 * u) - G >= 0 }
