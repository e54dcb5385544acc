# exact_filter.g — the header constant is at least 6 gamma(8) / (1 - u)^6, u = 1b-53 (the double filter).
#
# header: rtri::bounds::exact_filter = 0x1.8000000000010p-48
# covers: rtri::bounds::exact_filter as used by rtri::detail::exact_kernel for the bounds
#         Bd, Bu, Bv (det, u.det, v.det) and the bound of t.det in the float output test;
#         proofs/06-exact.md § 6.1.4 (the requirement and its (1 - u) count).
# A sign-certifying bound of one triple product x (6 monomials) is c * fl(M), M the product of
# the max-norms of x's three vectors, computed in double. Worst case, N_t = e1 . (b x e0) for
# float input: each monomial has 8 roundings (gamma(8)), the three max-norms are of rounded
# differences (|exact| <= |rounded| / (1 - u), three factors), M takes two roundings and
# c * M one: c >= 6 gamma(8) / (1 - u)^6. (det, N_u, N_v: 6 gamma(7) / (1 - u)^5 for float
# input, 6 gamma(7) / (1 - u)^6 for double input with the added underflow term; both smaller.)
# The required value is about 48u (1 + 14u); the header's is 48u (1 + 21.3u). A larger
# constant is also proven (a larger bound only certifies less), which proofs/check.sh accepts.
u = 1b-53;
g8 = 8 * u / (1 - 8 * u);
exact_filter = 0x1.8000000000010p-48;

{ exact_filter - 6 * g8 / ((1 - u) * (1 - u) * (1 - u) * (1 - u) * (1 - u) * (1 - u)) >= 0 }
