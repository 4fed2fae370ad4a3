#include "orienteer/ui/orienteer_args.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>

namespace orienteer::ui {

namespace {

constexpr int kMaxSide = 16384;

bool endsWithPng(const std::string& name) {
    if (name.size() < 5) return false;
    std::string suffix = name.substr(name.size() - 4);
    std::transform(suffix.begin(), suffix.end(), suffix.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return suffix == ".png";
}

std::optional<int> parseSide(std::string_view digits) {
    if (digits.empty() || digits.size() > 5) return std::nullopt;
    if (!std::all_of(digits.begin(), digits.end(),
                     [](unsigned char c) { return std::isdigit(c) != 0; }))
        return std::nullopt;
    int value = 0;
    std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (value < 1 || value > kMaxSide) return std::nullopt;
    return value;
}

} // namespace

QSize parseWindowSize(std::string_view text) {
    const auto x = text.find_first_of("xX");
    if (x != std::string_view::npos) {
        const auto w = parseSide(text.substr(0, x));
        const auto h = parseSide(text.substr(x + 1));
        if (w && h) return QSize(*w, *h);
    }
    throw UsageError("--size: expected WxH with whole numbers from 1 to " +
                     std::to_string(kMaxSide) + " (e.g. 1280x800), got '" + std::string(text) +
                     "'");
}

OrienteerArgs parseOrienteerArgs(const std::vector<std::string>& args) {
    OrienteerArgs result;
    for (const std::string& a : args)
        if (a == "--help" || a == "-h") {
            result.help = true;
            return result;
        }

    std::optional<std::string> sizeText;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        if (arg.size() < 2 || arg[0] != '-') {
            if (result.scene)
                throw UsageError("unexpected argument '" + arg + "': only one SCENE is taken (" +
                                 "SCENE is '" + *result.scene + "')");
            result.scene = arg;
            continue;
        }
        const auto eq = arg.find('=');
        const std::string name = arg.substr(0, eq);
        std::optional<std::string>* slot = nullptr;
        if (name == "--map")
            slot = &result.map;
        else if (name == "--at")
            slot = &result.at;
        else if (name == "--screenshot")
            slot = &result.screenshot;
        else if (name == "--size")
            slot = &sizeText;
        else if (name == "--drive")
            slot = &result.drive;
        else if (name == "--free")
            slot = &result.free;
        else
            throw UsageError("unknown option '" + name + "' (see orienteer --help)");
        if (slot->has_value()) throw UsageError(name + " given twice");
        if (eq != std::string::npos) {
            *slot = arg.substr(eq + 1);
        } else {
            if (i + 1 >= args.size()) throw UsageError(name + " needs a value");
            *slot = args[++i];
        }
        if ((*slot)->empty()) throw UsageError(name + " needs a non-empty value");
    }

    if (sizeText) result.size = parseWindowSize(*sizeText);
    if (!result.scene) {
        for (const auto& [given, name] :
             {std::pair{&result.map, "--map"}, std::pair{&result.at, "--at"},
              std::pair{&result.screenshot, "--screenshot"}, std::pair{&result.drive, "--drive"},
              std::pair{&result.free, "--free"}})
            if (given->has_value()) throw UsageError(std::string(name) + " needs a SCENE file");
    }
    if (result.free && !result.drive)
        throw UsageError("--free needs --drive (the DOFs that drive the mechanism)");
    if (result.drive && !result.map)
        throw UsageError("--drive needs --map MAP (an analytic map of the scene, or a cell-tree "
                         "one for an approximate drive)");
    if (result.screenshot) {
        if (!result.at)
            throw UsageError("--screenshot needs --at CONFIG (the configuration to show)");
        if (!endsWithPng(*result.screenshot))
            throw UsageError("--screenshot: expected a file name ending in .png, got '" +
                             *result.screenshot + "'");
    }
    return result;
}

} // namespace orienteer::ui
