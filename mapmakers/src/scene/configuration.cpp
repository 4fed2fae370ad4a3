#include "orienteer/mapmakers/scene/configuration.hpp"

#include "orienteer/mapmakers/periodic.hpp"

#include <charconv>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace orienteer::mapmakers {

namespace {

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t'))
        s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
        s.remove_suffix(1);
    return s;
}

std::string fmt(double v) {
    std::ostringstream s;
    s << std::setprecision(17) << v;
    return s.str();
}

std::string fmtShort(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

} // namespace

Configuration initialConfiguration(const Scene& scene) {
    Configuration q;
    for (const auto& ref : scene.dofRefs) {
        if (ref.owner == DofRef::Owner::Nomad)
            q.values.push_back(scene.nomads[ref.body].initial[ref.index]);
        else if (ref.owner == DofRef::Owner::Parameter)
            q.values.push_back(scene.parameters[ref.body].value);
        else
            q.values.push_back(scene.manipulators[ref.body].initial[ref.index]);
    }
    return q;
}

std::vector<std::string> splitList(std::string_view text) {
    std::vector<std::string> items;
    std::istringstream in{std::string(text)};
    for (std::string item; std::getline(in, item, ',');) {
        const auto b = item.find_first_not_of(" \t"), e = item.find_last_not_of(" \t");
        items.push_back(b == std::string::npos ? "" : item.substr(b, e - b + 1));
    }
    return items;
}

double parseNumber(std::string_view text, const std::string& what) {
    const std::string_view t = trim(text);
    double v = 0;
    const char* begin = t.data();
    const char* end = t.data() + t.size();
    if (!t.empty() && *begin == '+') ++begin;
    const auto [ptr, ec] = std::from_chars(begin, end, v);
    if (t.empty() || ec != std::errc() || ptr != end || !std::isfinite(v))
        throw ConfigError(what + ": malformed number '" + std::string(t) +
                          "' (expected a finite number)");
    return v;
}

void checkInRange(const Scene& scene, const Configuration& q) {
    if (q.size() != scene.dofs.size())
        throw ConfigError("expected " + std::to_string(scene.dofs.size()) + " DOF values, got " +
                          std::to_string(q.size()));
    for (std::size_t i = 0; i < q.size(); ++i) {
        const Dof& d = scene.dofs[i];
        if (!d.contains(q[i]))
            throw ConfigError(d.fullName + "=" + fmtShort(q[i]) + " is outside its range [" +
                              fmtShort(d.lo) + ", " + fmtShort(d.hi) + "]");
    }
}

void wrapInRange(const Scene& scene, Configuration& q) {
    if (q.size() == scene.dofs.size()) wrapConfiguration(scene.dofs, q.values);
    checkInRange(scene, q);
}

Configuration parseConfiguration(const Scene& scene, std::string_view text, MissingDofs missing) {
    Configuration q = initialConfiguration(scene);
    std::vector<bool> given(q.size(), false);
    std::size_t start = 0;
    bool any = false;
    while (start <= text.size()) {
        std::size_t comma = text.find(',', start);
        if (comma == std::string_view::npos) comma = text.size();
        const std::string_view item = trim(text.substr(start, comma - start));
        start = comma + 1;
        if (item.empty()) {
            if (comma == text.size() && any) break; // trailing comma
            throw ConfigError("empty item in configuration '" + std::string(text) +
                              "' (expected NAME=VALUE, ...)");
        }
        any = true;
        const std::size_t eq = item.find('=');
        if (eq == std::string_view::npos)
            throw ConfigError("'" + std::string(item) + "' is not NAME=VALUE");
        const std::string name(trim(item.substr(0, eq)));
        const std::size_t i = scene.dofIndex(name);
        if (given[i]) throw ConfigError("DOF " + scene.dofs[i].fullName + " is given twice");
        given[i] = true;
        q[i] = parseNumber(item.substr(eq + 1), scene.dofs[i].fullName);
        if (comma == text.size()) break;
    }
    if (missing == MissingDofs::Error) {
        std::string absent;
        for (std::size_t i = 0; i < given.size(); ++i)
            if (!given[i]) absent += (absent.empty() ? "" : ", ") + scene.dofs[i].fullName;
        if (!absent.empty()) throw ConfigError("configuration lacks DOF " + absent);
    }
    wrapInRange(scene, q);
    return q;
}

std::string formatConfiguration(const Scene& scene, const Configuration& q) {
    std::string s;
    for (std::size_t i = 0; i < q.size() && i < scene.dofs.size(); ++i)
        s += (i ? "," : "") + scene.dofs[i].fullName + "=" + fmt(q[i]);
    return s;
}

} // namespace orienteer::mapmakers
