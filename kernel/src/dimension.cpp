#include "orienteer/kernel/dimension.hpp"

#include <deque>
#include <mutex>
#include <stdexcept>
#include <unordered_map>

namespace orienteer::kernel {
namespace {

struct Registry {
    std::mutex mutex;
    std::deque<std::string> names; // deque: references stay valid as it grows
    std::unordered_map<std::string_view, std::uint32_t> byName;
    std::uint64_t freshCounter = 0;
};

Registry& registry() {
    static Registry r;
    return r;
}

// Caller holds the mutex.
std::uint32_t create(Registry& r, std::string_view name) {
    auto index = static_cast<std::uint32_t>(r.names.size());
    r.names.emplace_back(name);
    r.byName.emplace(r.names.back(), index);
    return index;
}

} // namespace

Dimension Dimension::named(std::string_view name) {
    Registry& r = registry();
    std::lock_guard lock(r.mutex);
    if (auto it = r.byName.find(name); it != r.byName.end()) return Dimension(it->second);
    return Dimension(create(r, name));
}

Dimension Dimension::fresh(std::string_view prefix) {
    Registry& r = registry();
    std::lock_guard lock(r.mutex);
    for (;;) {
        std::string candidate = std::string(prefix) + "#" + std::to_string(r.freshCounter++);
        if (!r.byName.contains(candidate)) return Dimension(create(r, candidate));
    }
}

std::uint32_t Dimension::count() {
    Registry& r = registry();
    std::lock_guard lock(r.mutex);
    return static_cast<std::uint32_t>(r.names.size());
}

std::string Dimension::name() const {
    Registry& r = registry();
    std::lock_guard lock(r.mutex);
    return r.names.at(index_);
}

Dimension Dimension::fromIndex(std::uint32_t index) {
    Registry& r = registry();
    std::lock_guard lock(r.mutex);
    if (index >= r.names.size())
        throw std::out_of_range("Dimension::fromIndex: no dimension with index " +
                                std::to_string(index));
    return Dimension(index);
}

std::uint32_t dimensionCount() {
    return Dimension::count();
}

} // namespace orienteer::kernel
