# fast_det_lemma_float.g — lemma fast_det with the header constant and a real rounding, T = float:
#     |fl(det) - det| <= thr = fl(fast_det * fl(M)).
#
# header: rtri::bounds::fast_det<float> = 0x1.c01p-22
# covers: rtri::detail::fast_kernel, epsilon::relative (thr = bounds::fast_det<T> * M, the det
#         test |det| > thr), with or without FMA contraction; proofs/03-fast-mode.md § 3.
# Variables: M = fl(M), the computed |e0| . (|D| xabs |e1|); A = A_d, its exact value on the
# exact differences; E = (fl(det) - det) / A_d, so the error of det is A * E.
# Hypotheses, from the monomial lemma (proofs § 2; det_path_float.g, det_path_fma_float.g):
#   |E| <= G7 and fl(M) = A_d (1 + theta) with |theta| <= G7, G7 = 7u + 22u^2 = 117440534b-48;
#   the product fast_det * fl(M) is normal (1b-103 <= fl(M) <= max); the range of A follows.
# Claim: thr - A_d |E| >= 0. Then |fl(det)| > thr implies sign(fl(det)) = sign(det) != 0.
@rnd = float<ieee_32, ne>;

fast_det = 0x1.c01p-22;
thr = rnd(fast_det * M);

{ M in [1b-103, 0x1.fffffep127] /\ A in [1b-104, 1b128]
  /\ M -/ A in [-117440534b-48, 117440534b-48] /\ |E| <= 117440534b-48
  -> thr - A * |E| >= 0 }

# hint: thr - A|E| = A (fast_det (thr / (fast_det M)) (M / A) - |E|), each ratio 1 + its error
thr - A * |E| -> A * (fast_det * (1 + (thr - fast_det * M) / (fast_det * M)) * (1 + (M - A) / A) - |E|)
  { A <> 0, M <> 0 };
