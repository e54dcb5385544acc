# gamma7_float.g — the dyadic path bound G7 is at most gamma(7) = 7u / (1 - 7u), u = 1b-24, T = float.
#
# covers: the constant gamma(7) of the error bands (proofs/03-fast-mode.md § 1 and § 4; the
#         property suite's tests/property/bands.hpp computes gamma(n) exactly as a rational).
# det_path_float.g proves that 7 stacked roundings stay within [1 - 7u, 1 + G7]; this script proves
# G7 <= gamma(7), so |(product of 7 factors) - 1| <= gamma(7) (lemma G of § 1). The lower
# side, 7u <= gamma(7), is immediate.
u = 1b-24;
G = 117440534b-48;

{ 7 * u / (1 - 7 * u) - G >= 0 }
