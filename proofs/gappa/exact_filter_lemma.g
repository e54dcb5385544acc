# exact_filter_lemma.g — the filter's bound for N_t with the header constant and the real roundings
# of the code, float input evaluated in double:  fl(exact_filter * fl(m1 * fl(mb * m0))) >= 6 G8 A.
#
# header: rtri::bounds::exact_filter = 0x1.8000000000010p-48
# covers: rtri::detail::exact_kernel (p2 = mb * m0, Mt = m1 * p2, the bound exact_filter * Mt
#         of the float output test; Md, Mu, Mv have fewer rounded factors), rtri::detail::maxabs;
#         proofs/06-exact.md § 6.1.3-6.1.4.
# Variables: m1, mb, m0 = the computed max-norms of the rounded differences e1, b, e0 (doubles);
# a1, ab, a0 = the max-norms of the exact differences; A = a1 ab a0, so that the sum of the
# absolute values of the 6 monomials of N_t is at most 6 A, and (exact_nt_path.g, G8 <= gamma(8)
# by gamma8_double.g) |fl(N_t) - N_t| <= G8 * 6 A, G8 = 8u + 29u^2 = 72057594037927965b-106.
# Hypotheses: m -/ a in [-u, u] for each max-norm (each rounded difference is its exact value
# times 1 + delta, |delta| <= u, and the max is taken exactly); float-input ranges (a nonzero
# difference of floats is at least 2^-149 and below 2^129; a zero max-norm makes N_t = 0 and
# the bound trivially sound). Claim: the bound is at least G8 * 6 A.
#@-Eprecision=200
@rnd = float<ieee_64, ne>;

exact_filter = 0x1.8000000000010p-48;
G8 = 72057594037927965b-106;
p2 = rnd(mb * m0);
Mt = rnd(m1 * p2);
Bt = rnd(exact_filter * Mt);
A  = a1 * ab * a0;

{ a1 in [1b-149, 1b129] /\ ab in [1b-149, 1b129] /\ a0 in [1b-149, 1b129]
  /\ m1 -/ a1 in [-1b-53, 1b-53] /\ mb -/ ab in [-1b-53, 1b-53] /\ m0 -/ a0 in [-1b-53, 1b-53]
  -> Bt - 6 * G8 * A >= 0 }

# hints: Bt - 6 G8 A = A (c (Bt / (c Mt)) (Mt / (m1 p2)) (p2 / (mb m0)) (m1 / a1) (mb / ab) (m0 / a0) - 6 G8),
# each ratio 1 + its relative error
Bt - 6 * G8 * A -> A * (exact_filter * (Bt / (exact_filter * Mt)) * (Mt / (m1 * p2)) * (p2 / (mb * m0))
                        * (m1 / a1) * (mb / ab) * (m0 / a0) - 6 * G8)
  { a1 <> 0, ab <> 0, a0 <> 0, Mt <> 0, p2 <> 0, m1 <> 0, mb <> 0, m0 <> 0 };
Bt / (exact_filter * Mt) -> 1 + (Bt - exact_filter * Mt) / (exact_filter * Mt) { Mt <> 0 };
Mt / (m1 * p2)           -> 1 + (Mt - m1 * p2) / (m1 * p2)                     { m1 * p2 <> 0 };
p2 / (mb * m0)           -> 1 + (p2 - mb * m0) / (mb * m0)                     { mb * m0 <> 0 };
m1 / a1                  -> 1 + (m1 - a1) / a1                                 { a1 <> 0 };
mb / ab                  -> 1 + (mb - ab) / ab                                 { ab <> 0 };
m0 / a0                  -> 1 + (m0 - a0) / a0                                 { a0 <> 0 };
