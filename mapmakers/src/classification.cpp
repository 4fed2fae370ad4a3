#include "orienteer/mapmakers/classification.hpp"

namespace orienteer::mapmakers {

std::string_view toString(Classification c) {
    switch (c) {
    case Classification::Safe:
        return "safe";
    case Classification::Prohibited:
        return "prohibited";
    case Classification::Contact:
        return "contact";
    }
    return "unknown";
}

std::optional<Classification> classificationFromString(std::string_view word) {
    if (word == "safe") return Classification::Safe;
    if (word == "prohibited") return Classification::Prohibited;
    if (word == "contact") return Classification::Contact;
    return std::nullopt;
}

} // namespace orienteer::mapmakers
