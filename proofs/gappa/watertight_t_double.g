# watertight_t_double.g — the header constant is at least K / (1 - 5u), double input, u = 1b-53.
#
# header: rtri::bounds::watertight_t<double> = 0x1.81p-50
# covers: rtri::bounds::watertight_t<double> as used by rtri::detail::watertight_kernel for the
#         conservative interval test (E = watertight_t * max|Z| * |q * det|);
#         proofs/05-watertight.md § 5 (Theorem T, the assembly of the bound).
# For double input each edge function is Kahan's algorithm, relative error at most 2u
# (Jeannerod, Louvet, Muller 2013; proofs § 3, hypothesis (H2)), so mu = 2u. Path lemmas:
#   rt = 5u + 10u^2  one term U*Z of Tn        (watertight_tn_path_double.g)
#   rd = 4u + 6u^2   one term U of det         (watertight_det_path_double.g)
#   g3 = 3u + 5u^2   den, q = 1/den, t = Tn*q  (watertight_t_chain.g)
#   1 - 5u           the evaluation of E       (watertight_e_eval.g)
# K = (g3 (1 + rt) + rt + rd) / (1 - rd); watertight_t >= K / (1 - 5u) suffices.
# The required value is 12u (1 + about 9u); the header's is 12.03125u.
#@-Eprecision=200
u = 1b-53;
rt = 5 * u + 10 * u * u;
rd = 4 * u + 6 * u * u;
g3 = 3 * u + 5 * u * u;
K = (g3 * (1 + rt) + rt + rd) / (1 - rd);
watertight_t = 0x1.81p-50;

{ watertight_t - K / (1 - 5 * u) >= 0 }
