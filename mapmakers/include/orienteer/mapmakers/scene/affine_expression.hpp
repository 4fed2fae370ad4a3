#pragma once
// Affine expressions of design parameters (docs/scene-format.md "Design parameters", thesis
// §9.7): a shape's number may be a string such as "0.5*w" or "2 - w/4". Only affine forms are
// accepted, c + Σ a_k p_k, so that a vertex affine in the parameters keeps the contact terms of
// the analytic mapmaker polynomial in them; a product of parameters is refused.
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>

namespace orienteer::mapmakers {

/// A malformed or non-affine expression; the message says what and where in the text.
class ExpressionError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

struct AffineForm {
    double constant = 0;
    std::map<std::string, double> coef; ///< parameter name → coefficient (never 0)

    bool isConstant() const { return coef.empty(); }
    /// The value with every parameter given by `values` (each coefficient's name must be there).
    double evaluate(const std::map<std::string, double>& values) const;
};

/// Parses numbers, parameter names, + − * /, unary signs and parentheses. A name is any run of
/// letters, digits and '_' starting with a letter or '_'. Throws ExpressionError for malformed
/// text, a product of two parameter terms, a division by a parameter term or by zero, and a
/// non-finite result. Names are not checked here (the loader checks them against `parameters`).
AffineForm parseAffine(std::string_view text);

} // namespace orienteer::mapmakers
