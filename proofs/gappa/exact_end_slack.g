# exact_end_slack.g — the factor of the double-word stage's end test covers its roundings.
# header: rtri::bounds::exact_end_slack = 0x1.0000000000004p+0
#
# covers: rtri::detail::dw_stage, the lambda `on_end` (Lemma TE, proofs/06-exact.md § 6.3d):
#     U = fl(fl(A_c * D_c) * c),  A_c = fl(|q0 - e| + max|y|),  D_c = fl(fl(|det_hi| + |det_lo|) + Bd),
# five roundings of non-negative values, each at least (1 - u) times its exact value when it is
# normal (a subnormal sum is exact; the two products' underflow, at most 2^-1075 each, is
# covered separately by the lattice quantum's floor 2^-1000). U is then at least
# c (1 - u)^5 times the exact bound A * D, and the lemma needs that to be at least A * D:
#     c (1 - u)^5 >= 1,   c = 1 + 2^-50,   u = 2^-53.
u = 1b-53;
c = 0x1.0000000000004p+0;

{ c * ((1 - u) * (1 - u) * (1 - u) * (1 - u) * (1 - u)) - 1 >= 0 }
