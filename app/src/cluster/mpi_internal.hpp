#pragma once
// What the MPI sources share: the job rank 0 broadcasts, message tags, byte packing and a wait
// that polls instead of spinning (Open MPI's blocking calls busy-wait, which on an
// oversubscribed machine takes the core from the rank doing the work).
#include <mpi.h>

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

namespace orienteer::cli::cluster::detail {

/// What rank 0 asks of the others, first byte of the job.
enum class Job : std::uint8_t { Quit = 0, Map = 1, Classify = 2 };

/// Point-to-point tags of the map's work queue.
enum Tag : int {
    kRequest = 1, ///< worker → 0: a finished slot (or none), and whether it wants a next one
    kTask = 2,    ///< 0 → worker: the next slot's index, or -1 when the queue is empty
    kFailed = 3,  ///< worker → 0: what went wrong there
};

struct Packer {
    std::string bytes;
    template <class T> void put(T v) {
        static_assert(std::is_trivially_copyable_v<T>);
        bytes.append(reinterpret_cast<const char*>(&v), sizeof v);
    }
    void str(std::string_view s) {
        put<std::uint64_t>(s.size());
        bytes.append(s);
    }
};

struct Unpacker {
    std::string_view bytes;
    std::size_t pos = 0;
    template <class T> T get() {
        static_assert(std::is_trivially_copyable_v<T>);
        if (bytes.size() - pos < sizeof(T)) throw std::runtime_error("truncated message");
        T v;
        std::memcpy(&v, bytes.data() + pos, sizeof v);
        pos += sizeof v;
        return v;
    }
    std::string_view str() {
        const auto n = get<std::uint64_t>();
        if (bytes.size() - pos < n) throw std::runtime_error("truncated message");
        const std::string_view s = bytes.substr(pos, n);
        pos += n;
        return s;
    }
    std::string_view rest() const { return bytes.substr(pos); }
};

int rank();
/// Completes a request, sleeping between tests.
void wait(MPI_Request& request);
/// Rank 0: sends the job to every other rank. Others: receives it.
void broadcast(std::string& job);
/// Receives the next message from any rank within `budgetSeconds` of polling (< 0: forever);
/// false when none came.
bool receive(int& source, int& tag, std::string& bytes, double budgetSeconds);
/// Sends bytes (at most 2^31 - 1).
void send(int dest, int tag, const std::string& bytes);

/// Set when rank 0 has given up on a job (cancelled, a rank failed): main() aborts every rank
/// instead of telling them to quit.
extern bool gAbort;
/// Why, for the rank that is gone, when rank 0 can tell: "rank 2 (pid 812 on node7) died".
std::string missingRank();
/// The same, async-signal-safe, into out (at most cap bytes); 0 when no rank on this host is
/// gone.
std::size_t missingRank(char* out, std::size_t cap);

/// The worker sides of the jobs.
void serveMap(Unpacker job);
void serveClassify(Unpacker job);

} // namespace orienteer::cli::cluster::detail
