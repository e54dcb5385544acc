# exact_range.g — no overflow in the double filter for float input: every rounded value on the
# longest path (a det monomial through tmin * det and nt - tmin * det) stays below 2^519.
#
# covers: rtri::detail::exact_kernel calling rtri::detail::solve with W = double on float input,
#         gmin = k.nt - lo_t * k.det (gmax alike); proofs/06-exact.md § 6.1.1 (lattice lemma, upper half).
# Gappa's IEEE formats have no largest exponent (they do not model overflow), so the relative-error
# scripts exact_nt_path.g and exact_g_path.g do not show that nothing overflows; this script does:
# each value below is at most 2^519 in Gappa's model, far below 2^1024, so the IEEE computation
# never leaves the finite range and agrees with the model step by step. The path:
#     E0x = fl(v1x - v0x), E1z = fl(v2z - v0z), p = fl(Dy * E1z), Px = fl(p - q),
#     m = fl(E0x * Px), s1 = fl(m + o1), d = fl(s1 + o2), w = fl(tmin * d), g = fl(nt - w)
# Hypotheses: the inputs are floats (|x| <= 0x1.fffffep127); the other operands have the form of a
# value on the path and the bound proven for it here (q like p: 2^258; o1, o2 like m: 2^388; nt
# like d: 2^390, since |b|, |e0|, |e1| <= 2^129 as E0x). The max-norm products Md, Mu, Mv, Mt
# (<= 2^387) and the bounds built from them are smaller still (by hand, § 6.1.1).
@rnd = float<ieee_64, ne>;

E0x = rnd(v1x - v0x);
E1z = rnd(v2z - v0z);
p   = rnd(Dy * E1z);
Px  = rnd(p - q);
m   = rnd(E0x * Px);
s1  = rnd(m + o1);
d   = rnd(s1 + o2);
w   = rnd(tmin * d);
g   = rnd(nt - w);

{ |v0x| <= 0x1.fffffep127 /\ |v1x| <= 0x1.fffffep127 /\ |Dy| <= 0x1.fffffep127
  /\ |v0z| <= 0x1.fffffep127 /\ |v2z| <= 0x1.fffffep127 /\ |tmin| <= 0x1.fffffep127
  /\ |q| <= 1b258 /\ |o1| <= 1b388 /\ |o2| <= 1b388 /\ |nt| <= 1b390
  -> |E0x| <= 1b129 /\ |E1z| <= 1b129 /\ |p| <= 1b258 /\ |Px| <= 1b259 /\ |m| <= 1b388
     /\ |s1| <= 1b389 /\ |d| <= 1b390 /\ |w| <= 1b518 /\ |g| <= 1b519 }
