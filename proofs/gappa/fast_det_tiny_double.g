# fast_det_tiny_double.g — lemma fast_det_tiny with the header constants and the real IEEE rounding
# of the threshold's own evaluation, T = double, for every FMA contraction pattern:
#     |fl(det) - det| <= thr = fl(fl(fast_det * M) + fl(fast_det_tiny * fl(s1 + 2)))
# (and the two fused forms), for every finite input with finite fl(det) and finite thr,
# subnormal products included.
#
# header: rtri::bounds::fast_det_tiny<double> = 0x1p-1073
# header: rtri::bounds::fast_det<double> = 0x1.c0000000001p-51
# covers: rtri::detail::fast_kernel, epsilon::relative (thr = bounds::fast_det<T> * M +
#         bounds::fast_det_tiny<T> * (s1 + T(2)), s1 = (|e0.x| + |e0.y|) + |e0.z|, the det test
#         |det| > thr); proofs/03-fast-mode.md § fast_det_tiny.
# Variables: M = fl(M), the computed |e0| . (|D| xabs |e1|); s1 the computed s1; A = A_d (exact
# differences); X = ||fl(e0)||_1 (exact sum of the computed |e0| components); Err = fl(det) - det.
# Constants: u = 2^-53, lam = 2^-1074 (smallest subnormal), G7 = 7u + 22u^2 >= (1 + u)^7 - 1.
# Hypotheses, BY HAND in proofs/03-fast-mode.md § fast_det_tiny (monomial lemma with the
# underflow model of underflow_double.g and exact subnormal sums of underflow_sum_double.g):
#   (h1) |Err| <= G7 A + B      (six monomials, <= 7 roundings each; six product/fma errors in P,
#                                each times |fl(e0_i)|, three in the dot: B = lam (1+u)^4 (X + 3/2))
#   (h2) M >= (1 - G7) A - B    (the same expansion for M; all its terms are >= 0)
#   (h3) s1 >= (1 - u)^2 X      (two additions of nonnegative floats; exact when subnormal)
#   M, s1 finite (else thr = +inf or NaN and every det test rejects); the ranges of A, X and Err
#   follow from (h1)-(h3).
# MACHINE-CHECKED here: with Gappa's float<ieee_64, ne> (gradual underflow) for each of the five
# roundings of thr (fl(c M) and fl(tau s2) may be subnormal, with absolute error up to lam/2), and
# for the three contraction patterns
#   thr0 = fl(fl(c M) + fl(tau s2)),  thr1 = fl(c M + fl(tau s2)),  thr2 = fl(fl(c M) + tau s2),
# the goal thr_i - |Err| >= 0 (one goal: the conjunction over the three patterns). Then |fl(det)| > thr implies sign(fl(det)) = sign(det) != 0, and
# det = 0 (zero-area triangle, ray in the plane) gives |fl(det)| <= thr: a miss.
# The hint splits thr_i - |Err| into nonnegative pieces; the case split on c M and tau s2 at 2^-1021
# separates the relative (normal) and absolute (subnormal) rounding errors. Needed, by this
# script: fast_det >= about 0x1.c00000000000aap-51 (0x1.c00000000000ap-51 is rejected,
# 0x1.c00000000000bp-51 proven) and fast_det_tiny >= about 1.25 lam (159/128 lam is rejected,
# 161/128 lam proven); 1.25 lam is not a double: the smallest double above it is 2 lam, the header's.
# Only fast_det and fast_det_tiny decide whether the goal is true; g, k1, k0 below appear only in
# the hints (Gappa may also close parts of the goal by its own automatic splitting). The internal
# precision is raised so that the hint constants KA, KX, K0 (differences of about 1e-30 relative)
# are evaluated with their sign.
#@-Eprecision=600
@rnd = float<ieee_64, ne>;

u = 1b-53;
lam = 1b-1074;
G7 = 63050394783186966b-106;
fast_det = 0x1.c0000000001p-51;
fast_det_tiny = 0x1p-1073;

# The right-hand side of (h1) after eliminating A with (h2) and X with (h3): |Err| <= R, with
# dyadic constants rounded up (so that no hint divides): g >= G7 / (1 - G7),
# k1 >= (1 + g) lam (1 + u)^4 / (1 - u)^2, k0 >= 3/2 (1 + g) lam (1 + u)^4 (exactly: the terms KA, KX, K0
# of L below are >= 0), each within a relative 1e-30 of the exact value.
g = 1439816487656056908238976948709757055154252333458951401296103163b-260;
k1 = 1606938044258992594819462739528544237518616942884580193468419b-1274;
k0 = 2410407066388488357011309344557118195397115641786516555956228b-1274;
B = lam * (1 + u) * (1 + u) * (1 + u) * (1 + u) * (X + 3b-1);
R = g * M + k1 * s1 + k0;

# The threshold, as fast_kernel evaluates it.
cM = fast_det * M;
a = rnd(cM);
s2 = rnd(s1 + 2);
ts = fast_det_tiny * s2;
b = rnd(ts);
thr0 = rnd(a + b);
thr1 = rnd(cM + b);
thr2 = rnd(a + ts);

# Pieces, each >= 0: one rounding each (T1, T2, U0-U2: fl(x) >= (1 - u) x - lam/2, or - lam for a
# final rounding in the bottom binade; T4: s1 + 2 is normal), and L (the hypotheses).
T1 = a - (1 - u) * cM + lam / 2;
T2 = b - (1 - u) * ts + lam / 2;
T4 = s2 - (1 - u) * (s1 + 2);
U0 = thr0 - (1 - u) * (a + b) + lam;
U1 = thr1 - (1 - u) * (cM + b) + lam;
U2 = thr2 - (1 - u) * (a + ts) + lam;
KA = g * (1 - G7) - G7;
KX = k1 * (1 - u) * (1 - u) - (1 + g) * lam * (1 + u) * (1 + u) * (1 + u) * (1 + u);
K0 = k0 - 3b-1 * (1 + g) * lam * (1 + u) * (1 + u) * (1 + u) * (1 + u);
L = g * (M - (1 - G7) * A + B) + k1 * (s1 - (1 - u) * (1 - u) * X) + (G7 * A + B - |Err|)
    + KA * A + KX * X + K0;

{ M in [0, 0x1.fffffffffffffp1023] /\ s1 in [0, 0x1.fffffffffffffp1023]
  /\ A in [0, 1b1025] /\ X in [0, 1b1025] /\ |Err| <= 1b1025
  /\ G7 * A + B - |Err| >= 0 /\ M - (1 - G7) * A + B >= 0 /\ s1 - (1 - u) * (1 - u) * X >= 0
  -> thr0 - |Err| >= 0 /\ thr1 - |Err| >= 0 /\ thr2 - |Err| >= 0 }

# hints: thr_i - |Err| = (thr_i - R) + L (an identity, checked by Gappa), and thr_i - R is a
# nonnegative combination of the one-rounding pieces plus terms linear in M, s1 and a constant
# whose coefficients are >= 0 exactly when the constants suffice.
thr0 - |Err| -> (thr0 - R) + L;
thr1 - |Err| -> (thr1 - R) + L;
thr2 - |Err| -> (thr2 - R) + L;
thr0 - R -> U0 + (1 - u) * T1 + (1 - u) * T2 + (1 - u) * (1 - u) * fast_det_tiny * T4
   + ((1 - u) * (1 - u) * fast_det - g) * M + ((1 - u) * (1 - u) * (1 - u) * fast_det_tiny - k1) * s1
   + (2 * (1 - u) * (1 - u) * (1 - u) * fast_det_tiny - (1 - u) * lam - lam - k0);
thr1 - R -> U1 + (1 - u) * T2 + (1 - u) * (1 - u) * fast_det_tiny * T4
   + ((1 - u) * fast_det - g) * M + ((1 - u) * (1 - u) * (1 - u) * fast_det_tiny - k1) * s1
   + (2 * (1 - u) * (1 - u) * (1 - u) * fast_det_tiny - (1 - u) * lam / 2 - lam - k0);
thr2 - R -> U2 + (1 - u) * T1 + (1 - u) * fast_det_tiny * T4
   + ((1 - u) * (1 - u) * fast_det - g) * M + ((1 - u) * (1 - u) * fast_det_tiny - k1) * s1
   + (2 * (1 - u) * (1 - u) * fast_det_tiny - (1 - u) * lam / 2 - lam - k0);
# each one-rounding piece in a relative form (normal range) and an absolute form (bottom binade)
T1 -> cM * ((a - cM) / cM + u) + lam / 2 { cM <> 0 };
T1 -> (a - cM) + u * cM + lam / 2;
T2 -> ts * ((b - ts) / ts + u) + lam / 2 { ts <> 0 };
T2 -> (b - ts) + u * ts + lam / 2;
T4 -> (s1 + 2) * ((s2 - (s1 + 2)) / (s1 + 2) + u) { s1 + 2 <> 0 };
U0 -> (a + b) * ((thr0 - (a + b)) / (a + b) + u) + lam { a + b <> 0 };
U0 -> (thr0 - (a + b)) + u * (a + b) + lam;
U1 -> (cM + b) * ((thr1 - (cM + b)) / (cM + b) + u) + lam { cM + b <> 0 };
U1 -> (thr1 - (cM + b)) + u * (cM + b) + lam;
U2 -> (a + ts) * ((thr2 - (a + ts)) / (a + ts) + u) + lam { a + ts <> 0 };
U2 -> (thr2 - (a + ts)) + u * (a + ts) + lam;
$ cM in (1b-1021), ts in (1b-1021);
