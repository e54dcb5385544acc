// variant_prelude.hpp — included first by each variant translation unit (see variants.hpp).
// The variant units include rtri.hpp inside a namespace of their own; the standard headers it
// uses must therefore be included here, at global scope, so that its own #include lines find
// them already included. The list is a superset of rtri.hpp's includes: if rtri.hpp starts to
// use another standard header, add it here (the symptom is a flood of errors from inside the
// standard library in mt_contract_on.cpp).
#pragma once

#include <algorithm>
#include <array>
#include <cfloat>
#include <climits>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>
#include <utility>

#include "variants.hpp"

#if defined(__FP_FAST_FMA) || defined(__FP_FAST_FMAF) || defined(__FMA__) || defined(__aarch64__)
#define RTRI_TOOLS_FMA_AVAILABLE true
#else
#define RTRI_TOOLS_FMA_AVAILABLE false
#endif
#if defined(__FAST_MATH__)
#define RTRI_TOOLS_FAST_MATH true
#else
#define RTRI_TOOLS_FAST_MATH false
#endif
