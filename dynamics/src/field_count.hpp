#pragma once
// The number of fields of an aggregate, found at compile time: the largest N for which
// T{x1, ..., xN} compiles, each x converting to any type. The record tables (run_record.cpp)
// compare it with their row count, so that a field added to a persisted struct and not to its
// table does not compile.
#include <cstddef>
#include <type_traits>
#include <utility>

namespace granet::dynamics::detail {

struct AnyField {
  template <class T>
  constexpr operator T() const noexcept;  // declared only: used in unevaluated contexts
};

template <class T, class... A>
constexpr auto brace_constructible(int) -> decltype(T{std::declval<A>()...}, std::true_type{});
template <class T, class... A>
constexpr std::false_type brace_constructible(...);

template <class T, class... A>
constexpr std::size_t field_count() {
  static_assert(std::is_aggregate_v<T>, "field_count needs an aggregate");
  if constexpr (decltype(brace_constructible<T, A..., AnyField>(0))::value)
    return field_count<T, A..., AnyField>();
  else
    return sizeof...(A);
}

}  // namespace granet::dynamics::detail
