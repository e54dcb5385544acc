# watertight_t_float.g — the header constant is at least K / (1 - 5u), float input, u = 1b-53.
#
# header: rtri::bounds::watertight_t<float> = 0x1.41p-50
# covers: rtri::bounds::watertight_t<float> as used by rtri::detail::watertight_kernel for the
#         conservative interval test (E = watertight_t * max|Z| * |q * det|);
#         proofs/05-watertight.md § 5 (Theorem T, the assembly of the bound).
# For float input the edge functions are exact values rounded once to double (mu = u), and
# everything after them runs in double. From the path lemmas (all machine-checked):
#   rt = 4u + 7u^2   one term U*Z of Tn        (watertight_tn_path_float.g)
#   rd = 3u + 4u^2   one term U of det         (watertight_det_path_float.g)
#   g3 = 3u + 5u^2   den, q = 1/den, t = Tn*q  (watertight_t_chain.g)
#   1 - 5u           the evaluation of E       (watertight_e_eval.g)
# Theorem T: |t - t_K| <= K max|Z| / |Dz| with K = (g3 (1 + rt) + rt + rd) / (1 - rd), and
# E >= (1 - 5u) watertight_t max|Z| / |Dz|; so watertight_t >= K / (1 - 5u) suffices.
# The required value is 10u (1 + about 6u); the header's is 10.03125u. A larger constant is
# also proven (a larger E only keeps more hits near the interval's ends).
u = 1b-53;
rt = 4 * u + 7 * u * u;
rd = 3 * u + 4 * u * u;
g3 = 3 * u + 5 * u * u;
K = (g3 * (1 + rt) + rt + rd) / (1 - rd);
watertight_t = 0x1.41p-50;

{ watertight_t - K / (1 - 5 * u) >= 0 }
