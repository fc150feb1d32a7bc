// Calls f with n as a compile-time constant (std::integral_constant<int, n>)
// for 1 <= n <= kMaxModes, so that the step's short loops over the modes have
// counts the compiler knows: it unrolls them and drops the prologues and
// epilogues that cost as much as the arithmetic at n = 8.
#pragma once

#include <type_traits>
#include <utility>

#include "hidden_symbols.h"
#include "parameters.h"

namespace tb TB_HIDDEN {

template <class F, int... N>
void with_fixed_size(int n, F&& f, std::integer_sequence<int, N...>) {
    (void)((n == N + 1 ? (f(std::integral_constant<int, N + 1>{}), true) : false) || ...);
}

template <class F>
void with_fixed_size(int n, F&& f) {
    with_fixed_size(n, f, std::make_integer_sequence<int, kMaxModes>{});
}

}  // namespace tb
