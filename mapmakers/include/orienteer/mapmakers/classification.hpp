#pragma once
// The three answers of docs/scene-format.md "Collisions" / docs/cspace.md: every map, the
// ground-truth checker and the UI speak this one vocabulary.
#include <cstdint>
#include <optional>
#include <string_view>

namespace orienteer::mapmakers {

enum class Classification : std::uint8_t {
    Safe,       ///< no two bodies of a collision pair touch
    Prohibited, ///< the interiors of some collision pair overlap
    Contact,    ///< some pair touches (within tolerance) and no interiors overlap
};

/// "safe" / "prohibited" / "contact", exactly as the CLI prints them.
std::string_view toString(Classification c);
/// Inverse of toString; nullopt for anything else.
std::optional<Classification> classificationFromString(std::string_view word);

} // namespace orienteer::mapmakers
