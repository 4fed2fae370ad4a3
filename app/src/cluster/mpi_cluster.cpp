// MPI start-up, the job loop of the ranks other than 0, and the waits they share.
#include "cluster.hpp"
#include "mpi_internal.hpp"

#include "orienteer/cli/cli.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <thread>
#include <vector>

namespace orienteer::cli::cluster {

namespace detail {

bool gAbort = false;

namespace {

int gRank = 0, gSize = 1;

struct Peer {
    long pid = 0;
    char host[64] = {};
};
std::vector<Peer> gPeers;

// Polling of every wait: the first tests 200 µs apart, then each interval twice the last up to
// 5 ms. A worker asks for its next slot before it builds the current one (mpi_map.cpp), so
// rank 0's answer is never awaited and its wait can sleep long; on a 2-core machine the
// 200 µs polling alone cost about 7 % of a core and preempted the building threads 5000 times a
// second (tests/bench/mpi_bench.sh).
constexpr auto kPollFirst = std::chrono::microseconds(200);
constexpr auto kPollMax = std::chrono::microseconds(5000);

/// Sleeps the current interval and lengthens the next.
void pollSleep(std::chrono::microseconds& interval) {
    std::this_thread::sleep_for(interval);
    interval = std::min(kPollMax, interval * 2);
}

} // namespace

int rank() {
    return gRank;
}

void wait(MPI_Request& request) {
    auto interval = kPollFirst;
    for (int done = 0;;) {
        MPI_Test(&request, &done, MPI_STATUS_IGNORE);
        if (done) return;
        pollSleep(interval);
    }
}

void broadcast(std::string& job) {
    std::uint64_t n = job.size();
    MPI_Request r;
    MPI_Ibcast(&n, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD, &r);
    wait(r);
    job.resize(n);
    if (n > static_cast<std::uint64_t>(INT32_MAX)) throw std::length_error("job too large");
    MPI_Ibcast(job.data(), static_cast<int>(n), MPI_BYTE, 0, MPI_COMM_WORLD, &r);
    wait(r);
}

bool receive(int& source, int& tag, std::string& bytes, double budgetSeconds) {
    const auto until = std::chrono::steady_clock::now() +
                       std::chrono::duration<double>(std::max(0.0, budgetSeconds));
    auto interval = kPollFirst;
    for (;;) {
        int flag = 0;
        MPI_Status st;
        MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
        if (flag) {
            int count = 0;
            MPI_Get_count(&st, MPI_BYTE, &count);
            bytes.resize(static_cast<std::size_t>(count));
            MPI_Recv(bytes.data(), count, MPI_BYTE, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD,
                     MPI_STATUS_IGNORE);
            source = st.MPI_SOURCE;
            tag = st.MPI_TAG;
            return true;
        }
        if (budgetSeconds >= 0 && std::chrono::steady_clock::now() >= until) return false;
        pollSleep(interval);
    }
}

void send(int dest, int tag, const std::string& bytes) {
    if (bytes.size() > static_cast<std::size_t>(INT32_MAX))
        throw std::length_error("a message of " + std::to_string(bytes.size()) +
                                " bytes is too large for MPI; use a deeper --split-depth");
    MPI_Request r;
    MPI_Isend(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, dest, tag, MPI_COMM_WORLD,
              &r);
    wait(r);
}

std::size_t missingRank(char* out, std::size_t cap) {
    // mpirun stops every rank when one dies; rank 0 is told by a SIGTERM, not by MPI. A rank on
    // this host whose process is gone is the one that died (mpirun names it too). Only
    // async-signal-safe calls: the SIGTERM handler reports with this.
    std::size_t n = 0;
    const auto put = [&](const char* s) {
        while (*s && n + 1 < cap)
            out[n++] = *s++;
    };
    const auto num = [&](long v) {
        char d[24];
        int k = 0;
        do {
            d[k++] = static_cast<char>('0' + v % 10);
            v /= 10;
        } while (v > 0 && k < 23);
        while (k > 0 && n + 1 < cap)
            out[n++] = d[--k];
    };
    for (std::size_t r = 1; r < gPeers.size(); ++r) {
        if (std::strcmp(gPeers[r].host, gPeers[0].host) != 0) continue;
        const int saved = errno;
        const bool gone = ::kill(static_cast<pid_t>(gPeers[r].pid), 0) != 0 && errno == ESRCH;
        errno = saved;
        if (!gone) continue;
        put("rank ");
        num(static_cast<long>(r));
        put(" (pid ");
        num(gPeers[r].pid);
        put(" on ");
        put(gPeers[0].host);
        put(") died");
        return n;
    }
    return 0;
}

std::string missingRank() {
    char text[160];
    return std::string(text, missingRank(text, sizeof text));
}

namespace {

/// Every rank but 0: run the jobs rank 0 sends until it says quit.
void serve() {
    for (;;) {
        std::string job;
        broadcast(job);
        Unpacker in{job};
        const auto kind = static_cast<Job>(in.get<std::uint8_t>());
        if (kind == Job::Quit) return;
        if (kind == Job::Map) serveMap(in);
        if (kind == Job::Classify) serveClassify(in);
    }
}

/// On one host, Open MPI's default choice of point-to-point layer probes UCX, which starts in
/// 0.28 s where ob1 over shared memory starts in 0.07 s (measured on a 2-core box,
/// tests/bench/mpi_bench.sh) and carries our few, small messages as well. So ob1 is chosen there
/// unless the user chose a layer (mpirun --mca pml …, or OMPI_MCA_pml). Across hosts Open MPI's
/// own choice stands.
void preferOb1OnOneHost() {
    const char* size = std::getenv("OMPI_COMM_WORLD_SIZE");
    const char* local = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE");
    if (!size || !local || std::strcmp(size, local) != 0) return;
    ::setenv("OMPI_MCA_pml", "ob1", /*overwrite=*/0);
}

bool underMpirun() {
    for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK"})
        if (std::getenv(v)) return true;
    return false;
}

} // namespace

} // namespace detail

int ranks() {
    return detail::gSize;
}

int defaultSplitDepth(int ranks, int deepest) {
    const int perRank = 5; // 2^5 = 32 slots a rank
    const int s = static_cast<int>(std::ceil(std::log2(std::max(1, ranks)))) + perRank;
    return std::clamp(s, 1, std::max(1, deepest));
}

int main(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    using namespace detail;
    if (!underMpirun()) return runCspace(args, out, err);
    preferOb1OnOneHost();
    int provided = 0;
    // Only the main thread of a rank calls MPI; oneTBB's threads build.
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    MPI_Comm_rank(MPI_COMM_WORLD, &gRank);
    MPI_Comm_size(MPI_COMM_WORLD, &gSize);
    Peer me;
    me.pid = static_cast<long>(::getpid());
    ::gethostname(me.host, sizeof me.host - 1);
    gPeers.resize(static_cast<std::size_t>(gSize));
    MPI_Gather(&me, sizeof me, MPI_BYTE, gPeers.data(), sizeof me, MPI_BYTE, 0, MPI_COMM_WORLD);
    int status = kExitOk;
    if (gRank == 0) {
        status = runCspace(args, out, err);
        out.flush();
        err.flush();
        if (gAbort) {
            // The job was given up with ranks still in it (or gone): stop them all.
            MPI_Abort(MPI_COMM_WORLD, status);
        }
        std::string quit(1, static_cast<char>(Job::Quit));
        broadcast(quit);
    } else {
        try {
            serve();
        } catch (const std::exception& e) {
            std::cerr << "cspace: rank " << gRank << ": " << e.what() << "\n";
            MPI_Abort(MPI_COMM_WORLD, kExitFailure);
        }
    }
    MPI_Finalize();
    return status;
}

} // namespace orienteer::cli::cluster
