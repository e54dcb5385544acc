# w_band_double.g — gamma(7) + u (1 + gamma(7)) <= gamma(8), u = 1b-53, T = double.
#
# covers: the gamma(8) of the w band |det - N_u - N_v| <= gamma(7) A_d + gamma(8) (A_u + A_v)
#         (proofs/03-fast-mode.md § 4, w band): the edge test rounds au + av once more after
#         N_u and N_v carry gamma(7) each (lemma G2 of § 1 with k = 7).
u = 1b-53;
g7 = 7 * u / (1 - 7 * u);
g8 = 8 * u / (1 - 8 * u);

{ g8 - (g7 + u * (1 + g7)) >= 0 }
