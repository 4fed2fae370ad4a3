#include "orienteer/kernel/version.hpp"
namespace orienteer::kernel {
const char* version() { return "0.1.0"; }
} // namespace orienteer::kernel
