#pragma once
// One-ulp outward steps for interval bounds (internal): detail::roundDown / roundUp, defined
// inline in the public interval header, where the inline interval operations need them.
#include "orienteer/kernel/interval.hpp"
