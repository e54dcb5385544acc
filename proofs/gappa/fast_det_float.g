# fast_det_float.g — the header constant is at least gamma(7) / ((1 - gamma(7)) (1 - u)), T = float.
#
# header: rtri::bounds::fast_det<float> = 0x1.c01p-22
# covers: rtri::bounds::fast_det<float> (0x1.c01p-22f in src/rtri.hpp) as used by
#         rtri::detail::fast_kernel for epsilon::relative; proofs/03-fast-mode.md § 3
#         (lemma fast_det, the sufficient condition on c). u = 1b-24, gamma(7) = 7u / (1 - 7u).
#         The required value is about 0x1.c0001a4p-22; any larger constant is also proven
#         (a larger threshold only rejects more), which proofs/check.sh accepts.
u = 1b-24;
g7 = 7 * u / (1 - 7 * u);
fast_det = 0x1.c01p-22;

{ fast_det - g7 / ((1 - g7) * (1 - u)) >= 0 }
