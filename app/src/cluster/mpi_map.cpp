// `mpirun -np N cspace map SCENE -o MAP --method NAME`: an omnimodel map built across the ranks
// (docs/cluster.md). Every rank builds the levels above the split depth; rank 0 hands out the
// slots below from one queue, to the other ranks as they ask (one slot ahead) and to a thread of
// its own, spills each finished subtree to an unlinked scratch file and, once all are in,
// streams the assembled map to the target (io/cell_tree_stream.hpp). Rank 0 holds one subtree
// at a time, never the map.
#include "cluster.hpp"
#include "mpi_internal.hpp"

#include "orienteer/cli/cli.hpp"
#include "orienteer/mapmakers/io/cell_tree_stream.hpp"
#include "orienteer/mapmakers/io/map_file.hpp"
#include "orienteer/mapmakers/omnimodel/omnimodel.hpp"
#include "orienteer/mapmakers/omnimodel/partition.hpp"

#include "orienteer/kernel/cancelled.hpp"
#include "orienteer/kernel/memory_meter.hpp"
#include "orienteer/kernel/serialize.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>
#include <mutex>
#include <sstream>
#include <thread>

namespace orienteer::cli::cluster {

namespace detail {

namespace {

using kernel::Dimension;
using kernel::Interval;
constexpr std::size_t kRecord = CellTree::kNodeRecordBytes;
constexpr std::uint64_t kNoPeak = UINT64_MAX;

// Ctrl-C to mpirun reaches rank 0 as SIGTERM, with the other ranks' and, soon after, mpirun's
// SIGKILL; output written later may never be relayed. So the handler itself says what happened
// (nothing can be written after it: the map's file is unnamed until committed, the scratch
// file unlinked) and the build then stops.
volatile std::sig_atomic_t gSignalled = 0;
std::atomic<bool> gStop{false}, gCommitted{false};

extern "C" void onClusterSignal(int) {
    if (gSignalled) return;
    gSignalled = 1;
    gStop.store(true);
    if (gCommitted.load()) return;
    char text[256];
    std::size_t n = 0;
    const auto put = [&](const char* s) {
        while (*s && n + 1 < sizeof text)
            text[n++] = *s++;
    };
    put("\ncspace map: ");
    const std::size_t gone = missingRank(text + n, sizeof text - n - 64);
    n += gone;
    put(gone ? "; the run failed" : "cancelled");
    put("; nothing written\n");
    (void)!::write(2, text, n);
}

std::uint64_t peakOf(const kernel::memory::PeakScope& p) {
    const auto b = p.peakBytes();
    return b ? static_cast<std::uint64_t>(*b) : kNoPeak;
}

std::string records(const Subtree& t) {
    std::string r(t.size() * kRecord, '\0');
    for (std::size_t i = 0; i < t.size(); ++i)
        CellTree::putNodeRecord(r.data() + i * kRecord, t[i]);
    return r;
}

std::uint64_t leavesOf(const Subtree& t) {
    std::uint64_t n = 0;
    for (const CellTree::Node& x : t)
        n += x.kind != CellTree::Kind::Split;
    return n;
}

// --- the job: options, the dimension table and the omnimodel ----------------------------------

std::string mapJob(const Omnimodel& om, const ProjectionOptions& o, int split) {
    Packer p;
    p.put<std::uint8_t>(static_cast<std::uint8_t>(Job::Map));
    p.put<std::uint8_t>(static_cast<std::uint8_t>(o.method));
    p.put<std::int32_t>(o.depth);
    p.put<std::uint32_t>(static_cast<std::uint32_t>(o.dofDepths.size()));
    for (int d : o.dofDepths)
        p.put<std::int32_t>(d);
    p.put<std::int32_t>(o.workspaceDepth);
    p.put<std::uint32_t>(o.threads);
    p.put<std::uint8_t>(o.merge);
    p.put<std::int32_t>(split);
    // Every dimension in index order: flats sort their terms and commutative operands are
    // ordered by hashes over dimension indices, so the other ranks' indices must be these for
    // their tapes to be rank 0's clause for clause.
    p.put<std::uint32_t>(Dimension::count());
    for (std::uint32_t i = 0; i < Dimension::count(); ++i)
        p.str(Dimension::fromIndex(i).name());
    p.put<std::uint32_t>(static_cast<std::uint32_t>(om.workspaceDims().size()));
    for (Dimension d : om.workspaceDims()) {
        p.put<std::uint32_t>(d.index());
        p.put<double>(om.workspaceBox()[d].lo());
        p.put<double>(om.workspaceBox()[d].hi());
    }
    p.put<std::uint32_t>(static_cast<std::uint32_t>(om.dofs().size()));
    for (const OmniDof& d : om.dofs()) {
        p.str(d.name);
        p.put<std::uint32_t>(d.dim.index());
        p.put<std::uint8_t>(static_cast<std::uint8_t>(d.type));
        p.put<double>(d.lo);
        p.put<double>(d.hi);
    }
    std::ostringstream set;
    kernel::writeSet(set, om.examined());
    p.str(set.str());
    return p.bytes;
}

struct MapJob {
    ProjectionOptions options;
    int split = 1;
    std::unique_ptr<Omnimodel> om;
};

MapJob readMapJob(Unpacker& in) {
    MapJob j;
    j.options.method = static_cast<ProjectionMethod>(in.get<std::uint8_t>());
    j.options.depth = in.get<std::int32_t>();
    for (auto n = in.get<std::uint32_t>(); n > 0; --n)
        j.options.dofDepths.push_back(in.get<std::int32_t>());
    j.options.workspaceDepth = in.get<std::int32_t>();
    j.options.threads = in.get<std::uint32_t>();
    j.options.merge = in.get<std::uint8_t>() != 0;
    j.split = in.get<std::int32_t>();
    const auto dims = in.get<std::uint32_t>();
    for (std::uint32_t i = 0; i < dims; ++i) {
        const std::string name(in.str());
        if (Dimension::named(name).index() != i)
            throw std::runtime_error("dimension '" + name +
                                     "' has another index here than on rank 0");
    }
    std::vector<Dimension> ws;
    kernel::Box wsBox;
    for (auto n = in.get<std::uint32_t>(); n > 0; --n) {
        const Dimension d = Dimension::fromIndex(in.get<std::uint32_t>());
        const double lo = in.get<double>(), hi = in.get<double>();
        ws.push_back(d);
        wsBox.set(d, Interval(lo, hi));
    }
    std::vector<OmniDof> dofs;
    for (auto n = in.get<std::uint32_t>(); n > 0; --n) {
        std::string name(in.str());
        const Dimension dim = Dimension::fromIndex(in.get<std::uint32_t>());
        const auto type = static_cast<DofType>(in.get<std::uint8_t>());
        const double lo = in.get<double>(), hi = in.get<double>();
        dofs.push_back(OmniDof{std::move(name), dim, type, lo, hi});
    }
    std::istringstream set{std::string(in.str())};
    j.om = std::make_unique<Omnimodel>(std::move(ws), std::move(wsBox), std::move(dofs),
                                       kernel::readSet(set));
    return j;
}

/// Finished subtrees, spilled as they come in any order to a file nobody can see (unlinked at
/// once, so it vanishes with the process however it ends), read back in map order.
class Spill {
  public:
    explicit Spill(const std::string& beside) {
        const auto slash = beside.rfind('/');
        std::string name =
            (slash == std::string::npos ? std::string(".") : beside.substr(0, slash)) +
            "/.cspace-spill-XXXXXX";
        fd_ = ::mkostemp(name.data(), O_CLOEXEC);
        if (fd_ < 0)
            throw MapFileError(beside +
                               ": cannot create a scratch file beside it: " + std::strerror(errno));
        ::unlink(name.c_str());
    }
    ~Spill() { ::close(fd_); }
    std::uint64_t append(const std::string& bytes) {
        const std::uint64_t at = size_;
        for (std::size_t done = 0; done < bytes.size();) {
            const ssize_t n = ::pwrite(fd_, bytes.data() + done, bytes.size() - done,
                                       static_cast<off_t>(size_ + done));
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) throw MapFileError(std::string("scratch file: ") + std::strerror(errno));
            done += static_cast<std::size_t>(n);
        }
        size_ += bytes.size();
        return at;
    }
    void read(std::uint64_t at, char* out, std::size_t n) const {
        for (std::size_t done = 0; done < n;) {
            const ssize_t r = ::pread(fd_, out + done, n - done, static_cast<off_t>(at + done));
            if (r < 0 && errno == EINTR) continue;
            if (r <= 0) throw MapFileError(std::string("scratch file: ") + std::strerror(errno));
            done += static_cast<std::size_t>(r);
        }
    }

  private:
    int fd_ = -1;
    std::uint64_t size_ = 0;
};

} // namespace

// --- the other ranks ---------------------------------------------------------------------------

void serveMap(Unpacker in) {
    const kernel::memory::PeakScope peak;
    try {
        MapJob job = readMapJob(in);
        PartitionedProjection top(*job.om, job.options, job.split);
        job.om.reset();
        // Each request carries the slot just finished (or none) and whether a next one is
        // wanted. The next is asked for before the current one is built, so it is here when the
        // build ends: rank 0 may answer late (its waits sleep up to 5 ms) without idling us.
        const auto request = [&](std::int64_t done, std::uint64_t boxes, const Subtree* t,
                                 bool want) {
            Packer req;
            req.put<std::int64_t>(done);
            req.put<std::uint8_t>(want);
            req.put<std::uint64_t>(boxes);
            req.put<std::uint64_t>(t ? leavesOf(*t) : 0);
            req.put<std::uint64_t>(peakOf(peak));
            if (t) req.bytes += records(*t);
            send(0, kRequest, req.bytes);
        };
        std::int64_t next = -1;
        MPI_Request r;
        request(-1, 0, nullptr, true);
        MPI_Irecv(&next, 1, MPI_INT64_T, 0, kTask, MPI_COMM_WORLD, &r);
        wait(r);
        while (next >= 0) {
            const std::int64_t slot = next;
            request(-1, 0, nullptr, true);
            MPI_Irecv(&next, 1, MPI_INT64_T, 0, kTask, MPI_COMM_WORLD, &r);
            const std::uint64_t before = top.boxesExamined();
            const Subtree t = top.buildSlot(static_cast<std::size_t>(slot));
            request(slot, top.boxesExamined() - before, &t, false);
            wait(r);
        }
    } catch (const std::exception& e) {
        send(0, kFailed, e.what());
    }
}

} // namespace detail

// --- rank 0 ------------------------------------------------------------------------------------

int buildMap(const Scene& scene, const ProjectionOptions& options, int splitDepth,
             const std::string& output, std::ostream& out, std::ostream& err) {
    using namespace detail;
    const auto start = std::chrono::steady_clock::now();
    const kernel::memory::PeakScope peak;
    const Omnimodel om = Omnimodel::fromScene(scene);
    // Everything a rank could refuse is refused here, before any other rank starts.
    Resolution res;
    try {
        res = resolveResolution(om, options);
    } catch (const std::invalid_argument& e) {
        throw CliError(scene.path + ": " + e.what());
    }
    const int deepest = PartitionedProjection::maxSplitDepth(res);
    if (deepest < 1)
        throw CliError("--depth 0 leaves nothing to divide among ranks; run without mpirun");
    const int split = splitDepth < 0 ? defaultSplitDepth(ranks(), deepest) : splitDepth;
    if (split < 1 || split > deepest)
        throw CliError("--split-depth: expected 1.." + std::to_string(deepest) +
                       " (the C-space halvings of this map), got " + std::to_string(split));
    gSignalled = 0;
    gStop = false;
    gCommitted = false;
    struct Handlers {
        void (*i)(int), (*t)(int);
        ~Handlers() {
            std::signal(SIGINT, i);
            std::signal(SIGTERM, t);
        }
    } handlers{std::signal(SIGINT, onClusterSignal), std::signal(SIGTERM, onClusterSignal)};
    std::string job = mapJob(om, options, split);
    broadcast(job);
    job = std::string();

    // From here on the other ranks are in the job: any failure stops them all (gAbort).
    struct Shared {
        std::mutex m;
        std::size_t next = 0, count = 0, recorded = 0;
    } q;
    const auto take = [&q]() -> std::int64_t {
        std::lock_guard lock(q.m);
        return q.next < q.count ? static_cast<std::int64_t>(q.next++) : -1;
    };
    std::thread local;
    std::atomic<bool> localDone{false};
    std::exception_ptr localError;
    // Rank 0's own building stops on Ctrl-C (mirrored from options.cancel) and on any failure.
    std::atomic<bool> stop{false}, over{false};
    ProjectionOptions mine = options;
    mine.cancel = &stop;
    mine.progress = nullptr;
    struct Mirror {
        std::atomic<bool>& over;
        std::thread t;
        ~Mirror() {
            over = true;
            t.join();
        }
    } mirror{over, std::thread([&] {
                 while (!over) {
                     if (gStop || (options.cancel && options.cancel->load())) stop = true;
                     std::this_thread::sleep_for(std::chrono::milliseconds(5));
                 }
             })};
    struct Join {
        std::thread& t;
        std::atomic<bool>& stop;
        ~Join() {
            stop = true;
            if (t.joinable()) t.join();
        }
    };
    try {
        PartitionedProjection top(om, mine, split);
        SubtreeAssembly assembly(top);
        Spill spill(output);
        const std::size_t n = top.slotCount();
        q.count = n;
        struct SlotAt {
            std::uint64_t at = 0, nodes = 0, leaves = 0;
            int rank = 0;
        };
        std::vector<SlotAt> slots(n);
        std::mutex spillMutex;
        const auto record = [&](std::size_t i, int rank, const std::string& bytes,
                                std::uint64_t leaves) {
            const std::uint64_t nodes = bytes.size() / kRecord;
            if (i >= n || nodes == 0 || bytes.size() % kRecord != 0)
                throw std::runtime_error("rank " + std::to_string(rank) +
                                         " sent a malformed subtree");
            std::lock_guard lock(spillMutex);
            slots[i] = SlotAt{spill.append(bytes), nodes, leaves, rank};
            assembly.setSlot(i, nodes, CellTree::nodeRecord(bytes.data()).kind);
            std::lock_guard qlock(q.m);
            ++q.recorded;
        };
        Join join{local, stop};
        local = std::thread([&] {
            try {
                for (std::int64_t i; (i = take()) >= 0;) {
                    const Subtree t = top.buildSlot(static_cast<std::size_t>(i));
                    record(static_cast<std::size_t>(i), 0, records(t), leavesOf(t));
                }
            } catch (...) {
                localError = std::current_exception();
            }
            localDone = true;
        });

        std::uint64_t workerBoxes = 0, peakBytes = peakOf(peak);
        int finished = 0; // ranks told the queue is empty
        const double slotShare = std::ldexp(1.0, -split);
        for (;;) {
            if (gStop || (options.cancel && options.cancel->load())) throw kernel::Cancelled();
            if (localDone && localError) std::rethrow_exception(localError);
            {
                std::lock_guard lock(q.m);
                if (options.progress)
                    options.progress(1.0 - static_cast<double>(n - q.recorded) * slotShare);
                if (finished == ranks() - 1 && localDone && q.recorded == n) break;
            }
            int source = 0, tag = 0;
            std::string msg;
            if (!receive(source, tag, msg, 0.05)) continue;
            if (tag == kFailed)
                throw std::runtime_error("rank " + std::to_string(source) + ": " + msg);
            Unpacker in{msg};
            const auto done = in.get<std::int64_t>();
            const bool want = in.get<std::uint8_t>() != 0;
            const auto boxes = in.get<std::uint64_t>();
            const auto leaves = in.get<std::uint64_t>();
            const auto rankPeak = in.get<std::uint64_t>();
            if (done >= 0) {
                record(static_cast<std::size_t>(done), source, std::string(in.rest()), leaves);
                workerBoxes += boxes;
            }
            if (rankPeak != kNoPeak && (peakBytes == kNoPeak || rankPeak > peakBytes))
                peakBytes = rankPeak;
            if (!want) continue;
            const std::int64_t next = take();
            MPI_Send(&next, 1, MPI_INT64_T, source, kTask, MPI_COMM_WORLD);
            if (next < 0) ++finished;
        }
        local.join();
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

        // Each rank's share of the leaves (leaves decided above the split count for rank 0).
        std::vector<std::uint64_t> rankLeaves(static_cast<std::size_t>(ranks()), 0);
        assembly.emit(
            [&](const CellTree::Node& x) { rankLeaves[0] += x.kind != CellTree::Kind::Split; },
            [&](std::size_t i, std::uint64_t) {
                rankLeaves[static_cast<std::size_t>(slots[i].rank)] += slots[i].leaves;
            });
        const auto self = peakOf(peak);
        if (self != kNoPeak && (peakBytes == kNoPeak || self > peakBytes)) peakBytes = self;
        MapStats stats = top.parameters();
        std::ostringstream time, shares;
        time.precision(6);
        time << seconds;
        std::uint64_t leaves = 0;
        for (std::size_t r = 0; r < rankLeaves.size(); ++r) {
            shares << (r ? "," : "") << r << ":" << rankLeaves[r];
            leaves += rankLeaves[r];
        }
        stats.entries["time_s"] = time.str();
        stats.entries["peak_memory_mb"] = kernel::memory::formatMegabytes(
            peakBytes == kNoPeak ? std::nullopt : std::optional<std::size_t>(peakBytes));
        stats.entries["threads"] = std::to_string(top.threads());
        stats.entries["boxes_examined"] = std::to_string(top.boxesExamined() + workerBoxes);
        stats.entries["ranks"] = std::to_string(ranks());
        stats.entries["rank_leaves"] = shares.str();

        CellTreeMapStream file(output, scene, top.method(), top.dofs(), stats,
                               assembly.nodeCount());
        std::string chunk;
        assembly.emit([&](const CellTree::Node& x) { file.node(x); },
                      [&](std::size_t i, std::uint64_t base) {
                          constexpr std::uint64_t kChunk = 1 << 16; // records at a time
                          for (std::uint64_t k = 0; k < slots[i].nodes; k += kChunk) {
                              const std::uint64_t m = std::min(kChunk, slots[i].nodes - k);
                              chunk.resize(m * kRecord);
                              spill.read(slots[i].at + k * kRecord, chunk.data(), chunk.size());
                              file.records(chunk.data(), m, base);
                          }
                          if (gStop) throw kernel::Cancelled();
                      });
        gCommitted = true; // a signal from here on changes nothing: the map is (nearly) in place
        file.commit();
        out << "wrote " << output << ": " << top.method() << " map of " << scene.dofs.size()
            << " DOFs, " << leaves << " leaves, built across " << ranks() << " ranks\n";
        return kExitOk;
    } catch (const kernel::Cancelled&) {
        gAbort = true;
        if (!gSignalled) err << "\ncspace map: cancelled; nothing written\n";
    } catch (const std::exception& e) {
        gAbort = true;
        if (!gSignalled) {
            const std::string gone = missingRank();
            err << "\ncspace map: " << (gone.empty() ? std::string(e.what()) : gone)
                << "; nothing written\n";
        }
    }
    return kExitFailure;
}

} // namespace orienteer::cli::cluster
