#include "orienteer/mapmakers/scene/affine_expression.hpp"

#include <cctype>
#include <charconv>
#include <cmath>

namespace orienteer::mapmakers {

double AffineForm::evaluate(const std::map<std::string, double>& values) const {
    double v = constant;
    for (const auto& [name, a] : coef)
        v += a * values.at(name);
    return v;
}

namespace {

AffineForm scaled(AffineForm f, double s) {
    f.constant *= s;
    for (auto it = f.coef.begin(); it != f.coef.end();) {
        it->second *= s;
        it = it->second == 0 ? f.coef.erase(it) : std::next(it);
    }
    return f;
}

AffineForm sum(AffineForm a, const AffineForm& b, double sign) {
    a.constant += sign * b.constant;
    for (const auto& [name, c] : b.coef) {
        const double v = (a.coef[name] += sign * c);
        if (v == 0) a.coef.erase(name);
    }
    return a;
}

// Recursive descent over  expr := term (('+'|'-') term)*,  term := unary (('*'|'/') unary)*,
// unary := ('+'|'-') unary | number | name | '(' expr ')'.
class Parser {
  public:
    explicit Parser(std::string_view text) : text_(text) {}

    AffineForm parse() {
        AffineForm f = expr();
        skipSpace();
        if (pos_ != text_.size()) fail("unexpected '" + std::string(1, text_[pos_]) + "'");
        if (!std::isfinite(f.constant)) fail("the value is not finite");
        for (const auto& [name, c] : f.coef)
            if (!std::isfinite(c)) fail("the coefficient of " + name + " is not finite");
        return f;
    }

  private:
    [[noreturn]] void fail(const std::string& what) const {
        throw ExpressionError("expression \"" + std::string(text_) + "\": " + what + " at column " +
                              std::to_string(pos_ + 1) +
                              " (expected an affine expression of parameter names and numbers, "
                              "e.g. \"2 - w/4\")");
    }

    void skipSpace() {
        while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_])))
            ++pos_;
    }

    bool accept(char c) {
        skipSpace();
        if (pos_ < text_.size() && text_[pos_] == c) {
            ++pos_;
            return true;
        }
        return false;
    }

    AffineForm expr() {
        AffineForm f = term();
        for (;;) {
            if (accept('+'))
                f = sum(f, term(), 1);
            else if (accept('-'))
                f = sum(f, term(), -1);
            else
                return f;
        }
    }

    AffineForm term() {
        AffineForm f = unary();
        for (;;) {
            const std::size_t at = pos_;
            if (accept('*')) {
                const AffineForm g = unary();
                if (!f.isConstant() && !g.isConstant()) {
                    pos_ = at;
                    fail("a product of parameters is not affine");
                }
                f = f.isConstant() ? scaled(g, f.constant) : scaled(f, g.constant);
            } else if (accept('/')) {
                const AffineForm g = unary();
                if (!g.isConstant()) {
                    pos_ = at;
                    fail("a division by a parameter is not affine");
                }
                if (g.constant == 0) {
                    pos_ = at;
                    fail("division by zero");
                }
                f = scaled(f, 1.0 / g.constant);
            } else {
                return f;
            }
        }
    }

    AffineForm unary() {
        if (accept('+')) return unary();
        if (accept('-')) return scaled(unary(), -1);
        if (accept('(')) {
            AffineForm f = expr();
            if (!accept(')')) fail("missing ')'");
            return f;
        }
        skipSpace();
        if (pos_ >= text_.size()) fail("missing a number or parameter name");
        const char c = text_[pos_];
        if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
            const std::size_t start = pos_;
            while (pos_ < text_.size() &&
                   (std::isalnum(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '_'))
                ++pos_;
            AffineForm f;
            f.coef[std::string(text_.substr(start, pos_ - start))] = 1;
            return f;
        }
        if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
            double v = 0;
            const auto [ptr, ec] =
                std::from_chars(text_.data() + pos_, text_.data() + text_.size(), v);
            if (ec != std::errc()) fail("malformed number");
            pos_ = static_cast<std::size_t>(ptr - text_.data());
            AffineForm f;
            f.constant = v;
            return f;
        }
        fail("unexpected '" + std::string(1, c) + "'");
    }

    std::string_view text_;
    std::size_t pos_ = 0;
};

} // namespace

AffineForm parseAffine(std::string_view text) {
    return Parser(text).parse();
}

} // namespace orienteer::mapmakers
