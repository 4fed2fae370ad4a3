#pragma once
// A point of the C-space: one value per DOF of Scene::dofs, in C-space order (docs/scene-format.md
// "Configuration names").
#include "orienteer/mapmakers/scene/scene.hpp"

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace orienteer::mapmakers {

/// Bad configuration text or values: unknown / ambiguous names, malformed numbers, out of range.
class ConfigError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

struct Configuration {
    std::vector<double> values;
    double operator[](std::size_t i) const { return values[i]; }
    double& operator[](std::size_t i) { return values[i]; }
    std::size_t size() const { return values.size(); }
    bool operator==(const Configuration&) const = default;
};

enum class MissingDofs { Error, UseInitial };

/// The scene's initial configuration (docs/scene-format.md "The initial configuration": a missing
/// value is 0 clamped into the range).
Configuration initialConfiguration(const Scene& scene);

/// Parses "slider.x=1.5,y=0,slider.theta=0.3" (full names, or bare names where unambiguous;
/// spaces around tokens allowed). A periodic DOF's value is wrapped into its range (modulo 2π,
/// docs/scene-format.md "Periodic DOFs"). Throws ConfigError naming the offending token for
/// unknown or ambiguous names, a DOF given twice, malformed numbers, values outside the DOF's
/// range (other DOFs), and (with MissingDofs::Error) DOFs not given.
Configuration parseConfiguration(const Scene& scene, std::string_view text,
                                 MissingDofs missing = MissingDofs::Error);

/// The items of a comma-separated list ("a, b,c"), each trimmed of blanks; an empty item stays.
std::vector<std::string> splitList(std::string_view text);

/// Parses one number in full (no trailing garbage, finite). Throws ConfigError naming `what`.
double parseNumber(std::string_view text, const std::string& what);

/// Throws ConfigError when a value is outside its DOF's range (or the size is wrong). Strict:
/// a periodic value must be wrapped first (wrapInRange).
void checkInRange(const Scene& scene, const Configuration& q);

/// Wraps every periodic value of q into its range (periodic.hpp wrapConfiguration), then
/// checkInRange: what every configuration read from the user goes through.
void wrapInRange(const Scene& scene, Configuration& q);

/// "slider.x=1.5,slider.y=0,..." with full names and round-trip precision.
std::string formatConfiguration(const Scene& scene, const Configuration& q);

} // namespace orienteer::mapmakers
