#include "orienteer/kernel/division.hpp"

namespace orienteer::kernel {

IntervalEvaluator& divisionEvaluator() {
    thread_local IntervalEvaluator evaluator; // one per thread: policies may fork (division.hpp)
    return evaluator;
}

} // namespace orienteer::kernel
