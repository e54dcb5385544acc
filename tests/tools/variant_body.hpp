// variant_body.hpp — the body shared by the variant translation units (see variants.hpp).
// Include it inside the variant's namespace, after rtri.hpp and mt1997.hpp, with variants.hpp
// included before that namespace. It defines run<T>(), which calls every kernel on one input.

struct no_probe : rtri::defaults {
  static constexpr bool reject_nonfinite = false;
};
struct eps_none : rtri::defaults {
  static constexpr rtri::epsilon epsilon = rtri::epsilon::none;
};
struct exact_mode : rtri::defaults {
  static constexpr rtri::mode mode = rtri::mode::exact;
};

template <class T>
::rtri_tools::answer<T> to_answer(const rtri::hit<T>& h) {
  return {h.hit, h.t, h.u, h.v};
}

template <class T>
::rtri_tools::variant_answers<T> run(const ::rtri_tools::flat_case<T>& c, bool with_exact) {
  const rtri::ray<T> r{{c.s[0], c.s[1], c.s[2]}, {c.d[0], c.d[1], c.d[2]}, c.tmin, c.tmax};
  const rtri::vec3<T> v0{c.a[0], c.a[1], c.a[2]}, v1{c.b[0], c.b[1], c.b[2]}, v2{c.c[0], c.c[1], c.c[2]};
  ::rtri_tools::variant_answers<T> out{};
  const mt1997_result<T> m = mt1997(r, v0, v1, v2);
  out.mt1997 = {m.hit, static_cast<int>(m.stage), m.det, m.u, m.v, m.t};
  out.fast_none = to_answer(rtri::intersect<eps_none>(r, v0, v1, v2));
  out.fast_default = to_answer(rtri::intersect(r, v0, v1, v2));
  out.fast_no_probe = to_answer(rtri::intersect<no_probe>(r, v0, v1, v2));
  if (with_exact) out.exact = to_answer(rtri::intersect<exact_mode>(r, v0, v1, v2));
  const rtri::terms<T> k = rtri::terms_of(r, v0, v1, v2);
  out.terms = {k.det, k.nu, k.nv, k.nt};
  return out;
}

inline ::rtri_tools::variant_answers<float> run_float(const ::rtri_tools::flat_case<float>& c, bool e) {
  return run(c, e);
}
inline ::rtri_tools::variant_answers<double> run_double(const ::rtri_tools::flat_case<double>& c, bool e) {
  return run(c, e);
}
