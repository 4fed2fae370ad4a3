#pragma once
// Stable binary format for sets (map files embed it). Layout, all integers little-endian:
//   magic "OrntSet\n" · u32 version (1) · u32 D · D × (u32 length, UTF-8 name)
//   · u32 N · N nodes · "END\n"
// Each node is written once (DAG sharing preserved), children before parents, the root last:
//   u8 op, then Constant: f64 · Var: u32 dim · Flat: u32 T, T × (u32 dim, f64 coefficient), f64
//   offset · Pow: u32 exponent, u32 child · other unary: u32 child · binary: u32 a, u32 b.
// Dimensions are referred to by name (indices differ between processes); doubles are stored
// bit-exact (IEEE-754 binary64). Children must refer to earlier nodes, so a stream is a DAG.
#include "orienteer/kernel/set.hpp"

#include <iosfwd>
#include <stdexcept>

namespace orienteer::kernel {

/// A set stream that cannot be read: truncated, wrong magic, newer version, bad contents.
class FormatError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

inline constexpr std::uint32_t kSetFormatVersion = 1;

void writeSet(std::ostream& os, const Set& s);
/// Reads one set written by writeSet; throws FormatError naming what is wrong and where.
Set readSet(std::istream& is);

} // namespace orienteer::kernel
