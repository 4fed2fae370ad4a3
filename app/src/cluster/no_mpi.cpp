// The build without MPI (ORIENTEER_MPI off, or Open MPI not found): one rank, always.
#include "cluster.hpp"

#include "orienteer/cli/cli.hpp"

#include <stdexcept>

namespace orienteer::cli::cluster {

int main(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    return runCspace(args, out, err);
}

int ranks() {
    return 1;
}

int defaultSplitDepth(int, int) {
    return 1;
}

int buildMap(const Scene&, const ProjectionOptions&, int, const std::string&, std::ostream&,
             std::ostream&) {
    throw std::logic_error("cspace was built without MPI");
}

std::vector<Classification> classifyBatch(const std::string&, const std::vector<double>&,
                                          std::size_t) {
    throw std::logic_error("cspace was built without MPI");
}

} // namespace orienteer::cli::cluster
