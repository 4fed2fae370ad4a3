#pragma once
// `cspace` across MPI ranks (docs/cluster.md). Built with Open MPI when CMake finds it
// (ORIENTEER_MPI, on by default): mpi_*.cpp; without it no_mpi.cpp, where every run has one rank.
//
// Under mpirun every rank runs the same command line. Rank 0 runs the command as one process
// would — parsing, checking and refusing bad input before any other rank does anything — and
// hands the parts that divide to the others: the omnimodel map's top-level subtrees
// (omnimodel/partition.hpp) from a dynamic queue, and the rows of a batch classification. The
// other ranks only ever serve rank 0; they read no file and write none, so the cluster needs no
// shared filesystem. Outside mpirun, nothing here starts MPI and cspace is the one-process
// program.
#include "orienteer/cli/cli_commands.hpp"
#include "orienteer/mapmakers/classification.hpp"
#include "orienteer/mapmakers/omnimodel/projection.hpp"
#include "orienteer/mapmakers/scene/scene.hpp"

#include <atomic>
#include <ostream>
#include <string>
#include <vector>

namespace orienteer::cli::cluster {

/// The program: under mpirun (and built with MPI) starts MPI, runs the command on rank 0 and
/// serves it on the others; otherwise runCspace.
int main(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

/// Ranks of this run: 1 outside mpirun.
int ranks();

/// The split depth a map across `ranks` ranks uses by default: enough slots to keep every rank
/// busy to the end (about 32 a rank), few enough that the levels above stay cheap.
int defaultSplitDepth(int ranks, int deepest);

/// `cspace map` of an omnimodel method across the ranks (ranks() > 1): rank 0 builds the levels
/// above `splitDepth`, hands slots out, streams them to `output` and writes it atomically.
/// `options` are checked (resolveResolution) by the caller; `options.cancel` is rank 0's
/// Ctrl-C. Returns the exit status.
int buildMap(const Scene& scene, const ProjectionOptions& options, int splitDepth,
             const std::string& output, std::ostream& out, std::ostream& err);

/// `cspace classify --batch` across the ranks: `configs` (rows of `dofs` values) split into
/// one contiguous run of rows a rank, the answers gathered back in row order. `mapFile` is
/// the map's path on rank 0 (its bytes are sent; the other ranks need no copy).
std::vector<Classification> classifyBatch(const std::string& mapFile,
                                          const std::vector<double>& configs, std::size_t dofs);

} // namespace orienteer::cli::cluster
