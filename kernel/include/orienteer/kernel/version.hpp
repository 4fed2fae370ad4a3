#pragma once
namespace orienteer::kernel {
/// Version of the kernel's serialised set format and library (bumped on incompatible change).
const char* version();
} // namespace orienteer::kernel
