#include "ops.hpp"

#include <stdexcept>
#include <string>

namespace orienteer::kernel {

namespace detail {
void notAnOperator(Op op) {
    const auto code = static_cast<int>(op);
    if (code > static_cast<int>(Op::Max))
        throw std::logic_error("kernel: opcode " + std::to_string(code) +
                               " is not an operation of the kernel (corrupt tape or node)");
    throw std::logic_error(std::string("kernel: ") + opName(op) +
                           " is a leaf, not an operator: it has no operands to apply it to");
}
} // namespace detail

Set applyOp(Op op, const Set& a, const Set& b, unsigned exponent) {
    return detail::applyRuntime(op, a, b, exponent);
}

} // namespace orienteer::kernel
