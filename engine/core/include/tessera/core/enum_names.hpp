#pragma once
// One table of names per enum type, written next to the enum and used by its parser (readEnum), its printer
// (enumName), the UI and the schema agreement tests. Names are in enumerator order: a name's index is the
// enumerator's value.
//
//   enum class Wrap { Repeat, Clamp, Mirror };
//   template <> struct EnumNames<Wrap> { static constexpr std::array<std::string_view, 3> kNames{"repeat", "clamp", "mirror"}; };
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tessera {

template <typename E>
struct EnumNames;

template <typename E>
[[nodiscard]] constexpr std::string_view enumName(E value) {
    return EnumNames<E>::kNames[static_cast<std::size_t>(value)];
}

template <typename E>
[[nodiscard]] std::optional<E> enumFromName(std::string_view name) {
    for (std::size_t i = 0; i < EnumNames<E>::kNames.size(); ++i)
        if (EnumNames<E>::kNames[i] == name) return static_cast<E>(i);
    return std::nullopt;
}

template <typename E>
[[nodiscard]] const std::vector<std::string>& enumNameList() {
    static const std::vector<std::string> names(EnumNames<E>::kNames.begin(), EnumNames<E>::kNames.end());
    return names;
}

}  // namespace tessera
