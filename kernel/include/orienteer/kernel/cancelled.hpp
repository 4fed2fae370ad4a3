#pragma once
// The one exception every long operation throws when its caller asks it to stop (map builds,
// omnimodel projections, and anything else that polls a cancel flag or a progress callback).
// Callers catch this single type whatever they started; it is defined in the kernel, the lowest
// layer, so every layer above can throw and catch it. Nothing is returned or written when it is
// thrown.
#include <stdexcept>

namespace orienteer::kernel {

class Cancelled : public std::runtime_error {
  public:
    Cancelled() : std::runtime_error("cancelled") {}
};

} // namespace orienteer::kernel
