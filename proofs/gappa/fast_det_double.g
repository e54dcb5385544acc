# fast_det_double.g — the header constant is at least gamma(7) / ((1 - gamma(7)) (1 - u)), T = double.
#
# header: rtri::bounds::fast_det<double> = 0x1.c0000000001p-51
# covers: rtri::bounds::fast_det<double> (0x1.c0000000001p-51 in src/rtri.hpp) as used by
#         rtri::detail::fast_kernel for epsilon::relative; proofs/03-fast-mode.md § 3
#         (lemma fast_det, the sufficient condition on c). u = 1b-53, gamma(7) = 7u / (1 - 7u).
#         The required value is about 0x1.c00000000000dp-51; any larger constant is also proven
#         (a larger threshold only rejects more), which proofs/check.sh accepts.
u = 1b-53;
g7 = 7 * u / (1 - 7 * u);
fast_det = 0x1.c0000000001p-51;

{ fast_det - g7 / ((1 - g7) * (1 - u)) >= 0 }
