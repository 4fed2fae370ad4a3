#pragma once
// The size of a set counted the thesis's way (§6.9, Tables 6.1–6.4): over the complete set tree,
// as if every shared node were written out again where it is used. svLis-m, like this kernel,
// stores the tree as a graph whose shared parts are pointers (§6.9: "the number of flats stored
// in memory will be considerably less"); Set::flatCount counts what is stored, this what the
// tables count.
#include "orienteer/kernel/set.hpp"

#include <cstddef>

namespace orienteer::kernel {

struct SetComposition {
    /// Flats (Flat and Var leaves: an axis-aligned plane is a flat too, §3.4.4) in the expanded
    /// tree. A double: expanded counts outgrow any integer type on large maps.
    double flats = 0;
    /// Primitives: maximal parts without a boolean (union, intersection, or a complement of
    /// one), each counted once per place it is used.
    double primitives = 0;
    /// The most flats in one primitive ("max prim contents").
    double maxPrimitiveFlats = 0;
};

SetComposition composition(const Set& s);

} // namespace orienteer::kernel
