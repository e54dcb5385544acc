# exact_filter_sum.g — the header constant is at least 6 gamma(9) / (1 - u)^8, u = 1b-53 (the double filter).
#
# header: rtri::bounds::exact_filter_sum = 0x1.e000000000010p-48
# covers: rtri::bounds::exact_filter_sum as used by rtri::detail::exact_kernel for the bounds
#         Bw of nw = (det - nu) - nv and Bgmin, Bgmax of nt - tmin det, tmax det - nt;
#         proofs/06-exact.md § 6.1.5.
# Each monomial of these sums has at most 9 roundings (gamma(9)): a det monomial through
# tmin * det and the subtraction, or through the two subtractions of nw (exact_g_path.g).
# The bound c * fl(sum of parts) loses, against the exact monomial sums: for Bw, two rounded
# max-norms and two products per M ((1 - u)^4), two additions of M's, c * (...), and for double
# input the addition of the underflow term; for Bgmin, Bgmax, three rounded max-norms and two
# products in Mt ((1 - u)^5; |lo| * Md likewise), one addition, c * (...), the underflow term:
# (1 - u)^8 in both. The required value is about 54u (1 + 17u); the header's is 60u (1 + 17.07u)
# (at least 6 gamma(10) / (1 - u)^7). A larger constant is also proven, which proofs/check.sh
# accepts.
u = 1b-53;
g9 = 9 * u / (1 - 9 * u);
exact_filter_sum = 0x1.e000000000010p-48;

{ exact_filter_sum - 6 * g9 / ((1 - u) * (1 - u) * (1 - u) * (1 - u) * (1 - u) * (1 - u) * (1 - u) * (1 - u)) >= 0 }
