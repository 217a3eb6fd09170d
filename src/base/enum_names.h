// One table of names per enum: the spelling users see (flags, settings, meta.json, errors) is
// written once, in enum order, beside the enum, and both directions come from it:
//   enum class Arch { Ltd, Dense, ZeroVelocity };
//   inline constexpr EnumNames<Arch, 3> kArchNames{{"ltd", "dense", "zero-velocity"}};
//   static_assert(kArchNames.size() == std::size_t(Arch::ZeroVelocity) + 1);
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace mocast {

template <class E, std::size_t N>
struct EnumNames {
  std::array<std::string_view, N> names;  // names[i] is the name of E(i)

  static constexpr std::size_t size() { return N; }
  // Every value, in enum order.
  static constexpr std::array<E, N> values() {
    std::array<E, N> v{};
    for (std::size_t i = 0; i < N; ++i) v[i] = static_cast<E>(i);
    return v;
  }
  constexpr std::string_view operator[](E e) const { return names[static_cast<std::size_t>(e)]; }
  constexpr std::optional<E> parse(std::string_view text) const {
    for (std::size_t i = 0; i < N; ++i)
      if (names[i] == text) return static_cast<E>(i);
    return std::nullopt;
  }
  // "a, b or c": the choices, for an error's hint or --help.
  std::string choices(std::string_view lastSeparator = " or ") const {
    std::string out;
    for (std::size_t i = 0; i < N; ++i)
      out += std::string(i == 0 ? "" : i + 1 == N ? lastSeparator : ", ") + std::string(names[i]);
    return out;
  }
};

}  // namespace mocast
