// `mpirun -np N cspace classify MAP --batch BIG.csv`: rank 0 reads and checks the map and every
// row, sends the map's bytes and one contiguous run of rows to each rank, classifies its own run
// and gathers the answers back in rank order, which is row order.
#include "cluster.hpp"
#include "mpi_internal.hpp"

#include "orienteer/mapmakers/io/map_file.hpp"

#include <fstream>
#include <sstream>

namespace orienteer::cli::cluster {

namespace detail {

namespace {

/// Rows [first, first + count) of rank r when `rows` rows are split among `size` ranks.
std::pair<std::size_t, std::size_t> runOf(int r, int size, std::size_t rows) {
    const std::size_t a = rows * static_cast<std::size_t>(r) / static_cast<std::size_t>(size);
    const std::size_t b = rows * static_cast<std::size_t>(r + 1) / static_cast<std::size_t>(size);
    return {a, b - a};
}

/// Every rank's part: scatter the rows, classify one's own, gather the answers on rank 0.
/// Returns the status of every rank on rank 0 (0 = answered).
std::vector<std::uint8_t> classifyRuns(const CSpaceMap* map, const std::vector<double>& all,
                                       std::size_t rows, std::size_t dofs,
                                       std::vector<std::uint8_t>& answers) {
    int size = 0;
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    std::vector<int> counts, offsets, rowCounts, rowOffsets;
    for (int r = 0; r < size; ++r) {
        const auto [first, count] = runOf(r, size, rows);
        counts.push_back(static_cast<int>(count * dofs));
        offsets.push_back(static_cast<int>(first * dofs));
        rowCounts.push_back(static_cast<int>(count));
        rowOffsets.push_back(static_cast<int>(first));
    }
    const auto [first, count] = runOf(rank(), size, rows);
    (void)first;
    std::vector<double> mine(count * dofs);
    MPI_Request req;
    MPI_Iscatterv(all.data(), counts.data(), offsets.data(), MPI_DOUBLE, mine.data(),
                  static_cast<int>(mine.size()), MPI_DOUBLE, 0, MPI_COMM_WORLD, &req);
    wait(req);
    std::uint8_t status = 0;
    std::vector<std::uint8_t> codes(count, 0);
    try {
        if (!map) throw std::runtime_error("no map");
        std::vector<Classification> out(count);
        map->classifyBatch(mine, out);
        for (std::size_t i = 0; i < count; ++i)
            codes[i] = static_cast<std::uint8_t>(out[i]);
    } catch (const std::exception&) {
        status = 1;
    }
    std::vector<std::uint8_t> statuses(static_cast<std::size_t>(size));
    MPI_Igather(&status, 1, MPI_UINT8_T, statuses.data(), 1, MPI_UINT8_T, 0, MPI_COMM_WORLD, &req);
    wait(req);
    answers.resize(rank() == 0 ? rows : 0);
    MPI_Igatherv(codes.data(), static_cast<int>(codes.size()), MPI_UINT8_T, answers.data(),
                 rowCounts.data(), rowOffsets.data(), MPI_UINT8_T, 0, MPI_COMM_WORLD, &req);
    wait(req);
    return statuses;
}

} // namespace

void serveClassify(Unpacker in) {
    const std::string bytes(in.str());
    const auto rows = in.get<std::uint64_t>();
    const auto dofs = in.get<std::uint64_t>();
    std::unique_ptr<CSpaceMap> map;
    try {
        map = loadMapFromBytes(bytes, "map from rank 0");
    } catch (const std::exception&) {
        // classifyRuns reports the failure to rank 0
    }
    std::vector<std::uint8_t> none;
    classifyRuns(map.get(), {}, rows, dofs, none);
}

} // namespace detail

std::vector<Classification> classifyBatch(const std::string& mapFile,
                                          const std::vector<double>& configs, std::size_t dofs) {
    using namespace detail;
    std::ifstream in(mapFile, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    const std::string bytes = s.str();
    const std::unique_ptr<CSpaceMap> map = loadMapFromBytes(bytes, mapFile);
    const std::size_t rows = dofs ? configs.size() / dofs : 0;
    Packer job;
    job.put<std::uint8_t>(static_cast<std::uint8_t>(Job::Classify));
    job.str(bytes);
    job.put<std::uint64_t>(rows);
    job.put<std::uint64_t>(dofs);
    broadcast(job.bytes);
    std::vector<std::uint8_t> codes;
    const std::vector<std::uint8_t> statuses = classifyRuns(map.get(), configs, rows, dofs, codes);
    for (std::size_t r = 0; r < statuses.size(); ++r)
        if (statuses[r] != 0)
            throw std::runtime_error("rank " + std::to_string(r) + " could not classify its rows");
    std::vector<Classification> answers;
    answers.reserve(rows);
    for (std::uint8_t c : codes)
        answers.push_back(static_cast<Classification>(c));
    return answers;
}

} // namespace orienteer::cli::cluster
