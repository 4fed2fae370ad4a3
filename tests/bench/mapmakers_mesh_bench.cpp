// Issue #13: the OMPL.app mesh problems end to end. For every problem (.cfg) of the OMPL.app data:
// import and decomposition time, analytic map time and peak memory, 1e5 batch classifications
// with the map, and beside them OMPL.app's own check of the same configurations: FCL on the raw
// triangle meshes. One table, the targets next to it.
//
//   mapmakers_mesh_bench [DATA_DIR] [--reps N] [--max-seconds S] [--max-mb M] [--n N]
//                        [--problem NAME]
//
// DATA_DIR: the OMPL.app data; default $ORIENTEER_OMPLAPP_DIR, else tests/data/omplapp (which
// holds only some problems: alpha-1.5 is in the full copy, e.g. /work/shared/data/omplapp).
// .cfg files are looked for in DATA_DIR, DATA_DIR/2D and DATA_DIR/3D; each of the five
// problems (Maze_planar, BugTrap_planar, cubicles, Easy, alpha-1.5) that is absent, or whose
// meshes are, is named as skipped. --problem: only problems whose file name contains NAME.
// Google Benchmark's --benchmark_repetitions=N (the `bench` target passes it) is --reps N; other
// --benchmark_* flags are ignored.
//
// Columns (each a median over --reps runs, default 5; a stage whose single run takes over 5 s
// runs once):
//   import s   `cspace import` in-process (orienteer::cli::runImport, docs/cspace.md "cspace
//              import"): cfg read, scene written, and the scene loaded with its meshes repaired
//              and decomposed (docs/scene-format.md "Meshes");
//   map s      PreciseMap::build of the loaded scene (thesis ch. 6, the analytic map);
//   peak MB    the build's own peak heap use, kernel::memory::PeakScope (kernel/memory_meter.hpp,
//              the counting allocator is linked into the benches);
//   classify   PreciseMap::classifyBatch of --n (default 1e5) uniform random configurations in the
//              DOF ranges (one thread);
//   FCL        the same configurations checked as OMPL.app checks them: an fcl::BVHModel<OBBRSS>
//              of each mesh's triangles as read (readMeshFile: Assimp with OMPL.app's flags, no
//              repair), the robot moved about its vertex mean (docs/cspace.md "cspace import"),
//              posed per configuration by docs/scene-format.md "The pose", fcl::collide (one
//              thread). Built here from the files; it shares nothing with the map's pieces;
//              When the first 1000 of them, extrapolated, would take over --max-seconds, that
//              estimate is printed ("~S est") instead, and the full batch is not run;
//   speed-up   FCL / classify;
//              FCL must find OMPL.app's start and goal free; the row says so when it does not;
//   map P%, FCL P%  of those configurations, the map's prohibited and FCL's colliding ones;
//   flats, pairs  the map's flats (kernel::Set::flatCount) and convex piece pairs in its union
//              (PreciseBuildInfo::piecePairs): what classify evaluates;
//   agree %    configurations (those classified) where the map and FCL agree (contact agrees with
//   either). The raw
//              meshes are surfaces: FCL misses a robot wholly inside an obstacle, and in 2-D the
//              map is of the footprint (docs/scene-format.md "2-D: the footprint").
// Every problem runs in a forked child (fresh peak memory; a build cannot be interrupted, so the
// child is killed): a single run longer than --max-seconds (default 60) or a map whose live heap
// passes --max-mb (default 4096) is printed "over budget", with what finished before.
#include "bench/bench_timing.hpp"
#include "orienteer/cli/cli_commands.hpp"
#include "orienteer/kernel/memory_meter.hpp"
#include "orienteer/mapmakers/precise/precise_map.hpp"
#include "orienteer/mapmakers/scene/mesh.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"

#include "bench/omplapp_fcl_check.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

using namespace orienteer::mapmakers;
namespace fs = std::filesystem;
namespace memory = orienteer::kernel::memory;

namespace {

using orienteer::bench::median;
using orienteer::bench::now;

struct Options {
    fs::path data;
    int reps = 5;
    double maxSeconds = 60;
    double maxMb = 4096;
    std::size_t n = 100000;
    std::string only;
};

// --- the child: one problem, every stage, one line over the pipe per single run ---------------

int gPipe = -1;

void send(const std::string& line) {
    const std::string l = line + "\n"; // < PIPE_BUF: one write, never interleaved
    [[maybe_unused]] const auto w = ::write(gPipe, l.data(), l.size());
}

std::string num(double v) {
    char b[64];
    std::snprintf(b, sizeof b, "%.9g", v);
    return b;
}

// A single run is repeated to --reps only while it stays short.
template <class F> void repeat(int reps, F&& run) {
    for (int r = 0; r < reps; ++r)
        if (run() > 5.0) break;
}

[[noreturn]] void child(const Options& o, const fs::path& cfg, const fs::path& tmp) {
    try {
        const std::string scenePath = (tmp / (cfg.stem().string() + ".json")).string();
        repeat(o.reps, [&] {
            std::ostringstream out, err;
            const double t0 = now();
            const int rc = orienteer::cli::runImport({cfg.string(), "-o", scenePath}, out, err);
            const double s = now() - t0;
            if (rc != 0) throw std::runtime_error("import failed: " + err.str());
            send("import " + num(s));
            if (static bool told = false; !told) { // the repairs and pieces (docs/cspace.md)
                told = true;
                std::istringstream notes(err.str());
                for (std::string l; std::getline(notes, l);)
                    send("note " + l.substr(0, 3000));
            }
            return s;
        });
        const Scene scene = loadScene(scenePath);
        const std::vector<Dof>& dofs = scene.dofs;
        const std::size_t d = dofs.size();
        send("dofs " + std::to_string(d));

        // Random configurations, uniform in the DOF ranges (the same for map and FCL).
        std::mt19937_64 rng(13);
        std::vector<double> configs(o.n * d);
        for (std::size_t i = 0; i < o.n; ++i)
            for (std::size_t k = 0; k < d; ++k)
                configs[i * d + k] =
                    std::uniform_real_distribution<double>(dofs[k].lo, dofs[k].hi)(rng);

        // OMPL.app's check: raw triangles, robot about its vertex mean (z dropped when planar).
        const orienteer::bench::OmplAppCheck fclCheck(cfg, dofs, scene.dims);
        // A check of the check: OMPL.app's start and goal are valid, so FCL must find them free
        // (the pose convention and the robot's shift right) and the map should too.
        auto fclFree = [&](const std::vector<double>& q) { return fclCheck.free(q.data()); };
        const std::vector<double> goal = scene.nomads[0].goal.value_or(scene.nomads[0].initial);
        send(std::string("endsfree ") + (fclFree(scene.nomads[0].initial) ? "1" : "0") +
             (fclFree(goal) ? "1" : "0"));
        std::vector<char> hit(o.n);
        send("stage fcl");
        repeat(o.reps, [&] {
            const double t0 = now();
            for (std::size_t i = 0; i < o.n; ++i)
                hit[i] = !fclCheck.free(configs.data() + i * d);
            const double s = now() - t0;
            send("fcl " + num(s));
            return s;
        });

        // The analytic map, its live heap watched: past --max-mb the child stops itself.
        std::atomic<bool> building{true};
        // Once a second its high-water mark above the stage's start goes to the parent, so a
        // killed build still tells how much it had taken.
        std::thread watch([&, base = static_cast<double>(memory::liveBytes().value_or(0))] {
            const double limit = o.maxMb * 1024 * 1024;
            double high = 0;
            for (int tick = 1; building.load(); ++tick) {
                if (const auto b = memory::liveBytes()) {
                    high = std::max(high, static_cast<double>(*b) - base);
                    if (static_cast<double>(*b) - base > limit) {
                        send("overmem " + num(high));
                        ::_exit(3);
                    }
                }
                if (tick % 50 == 0) send("heap " + num(high));
                std::this_thread::sleep_for(std::chrono::milliseconds(20));
            }
        });
        std::optional<PreciseMap> map;
        send("stage map");
        repeat(o.reps, [&] {
            map.reset();
            const memory::PeakScope peak;
            const double t0 = now();
            map.emplace(PreciseMap::build(scene));
            const double s = now() - t0;
            const auto bytes = peak.peakBytes();
            send("map " + num(s) + " " + (bytes ? num(static_cast<double>(*bytes)) : "-1"));
            send("size " + std::to_string(map->obstacle().flatCount()) + " " +
                 std::to_string(map->buildInfo().piecePairs));
            return s;
        });
        building = false;
        watch.join();

        std::vector<Classification> out(o.n);
        send("stage classify");
        // A probe of the first 1000 configurations first: when the whole batch would not fit
        // the budget, its extrapolation is reported (marked as such) instead of a killed run.
        const std::size_t probe = std::min<std::size_t>(o.n, 1000);
        double t0 = 0;
        for (int warm = 0; warm < 2; ++warm) { // the second is timed: allocations made
            t0 = now();
            map->classifyBatch(std::span<const double>(configs).first(probe * d),
                               std::span<Classification>(out).first(probe));
        }
        const double estimate =
            (now() - t0) * static_cast<double>(o.n) / static_cast<double>(probe);
        std::size_t checked = probe;
        if (estimate > o.maxSeconds) {
            send("classest " + num(estimate));
        } else {
            checked = o.n;
            repeat(o.reps, [&] {
                t0 = now();
                map->classifyBatch(configs, out);
                const double s = now() - t0;
                send("classify " + num(s));
                return s;
            });
        }
        std::size_t agree = 0, prohibited = 0, hits = 0;
        for (std::size_t i = 0; i < checked; ++i) {
            agree += out[i] == Classification::Contact ||
                     (out[i] == Classification::Prohibited) == static_cast<bool>(hit[i]);
            prohibited += out[i] == Classification::Prohibited;
            hits += hit[i] != 0;
        }
        const double pct = 100.0 / static_cast<double>(checked);
        send("agree " + num(pct * static_cast<double>(agree)) + " " +
             num(pct * static_cast<double>(prohibited)) + " " +
             num(pct * static_cast<double>(hits)));
        send("done");
        ::_exit(0);
    } catch (const std::exception& e) {
        std::string m = e.what();
        std::replace(m.begin(), m.end(), '\n', ' ');
        send("error " + m.substr(0, 400));
        ::_exit(2);
    }
}

// --- the parent: run the child under the budget, collect its lines -----------------------------

struct Result {
    std::map<std::string, std::vector<double>> runs; ///< stage → single-run seconds
    std::vector<double> peaks;                       ///< map peak bytes per run
    std::optional<double> agree;
    double heapSoFar = 0;                   ///< map stage: high-water heap bytes seen while it ran
    std::vector<std::string> notes;         ///< the import's notes: repairs, pieces
    double mapProhibited = 0, fclHits = 0;  ///< % of the configurations classified
    std::optional<double> classifyEstimate; ///< s for all, from 1000: the batch was over budget
    int dofs = 0;
    std::string endsFree;             ///< start, goal free under FCL: "11" both
    std::size_t flats = 0, pairs = 0; ///< the map's flats and piece pairs (its tape's size)
    std::string stalled;              ///< the stage running when the budget ran out
    std::string error;
    bool done = false;
};

Result run(const Options& o, const fs::path& cfg, const fs::path& tmp) {
    Result r;
    int fd[2];
    if (::pipe(fd) != 0) {
        r.error = "pipe failed";
        return r;
    }
    std::fflush(stdout);
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::close(fd[0]);
        gPipe = fd[1];
        child(o, cfg, tmp);
    }
    ::close(fd[1]);
    // The stage last announced: what was running when time ran out.
    std::string buffer, stage = "import";
    double deadline = now() + o.maxSeconds;
    for (;;) {
        pollfd p{fd[0], POLLIN, 0};
        const double left = deadline - now();
        if (left <= 0 || ::poll(&p, 1, static_cast<int>(left * 1000) + 1) == 0) {
            if (now() < deadline) continue;
            ::kill(pid, SIGKILL);
            r.stalled = stage;
            break;
        }
        char b[4096];
        const auto got = ::read(fd[0], b, sizeof b);
        if (got <= 0) break;
        buffer.append(b, static_cast<std::size_t>(got));
        for (std::size_t e; (e = buffer.find('\n')) != std::string::npos; buffer.erase(0, e + 1)) {
            std::istringstream line(buffer.substr(0, e));
            std::string key;
            line >> key;
            if (key == "heap") { // progress, not a finished run: the deadline stands
                double h = 0;
                line >> h;
                r.heapSoFar = std::max(r.heapSoFar, h);
                continue;
            }
            deadline = now() + o.maxSeconds; // each single run has the whole budget
            std::fprintf(stderr, "  %s: %s\n", cfg.stem().c_str(), buffer.substr(0, e).c_str());
            if (key == "error") {
                std::getline(line >> std::ws, r.error);
            } else if (key == "note") {
                std::string n;
                std::getline(line >> std::ws, n);
                r.notes.push_back(n);
            } else if (key == "overmem") {
                line >> r.heapSoFar;
                r.stalled = "map (live heap over --max-mb)";
            } else if (key == "stage") {
                line >> stage;
            } else if (key == "endsfree") {
                line >> r.endsFree;
            } else if (key == "dofs") {
                line >> r.dofs;
            } else if (key == "classest") {
                double e = 0;
                line >> e;
                r.classifyEstimate = e;
            } else if (key == "size") {
                line >> r.flats >> r.pairs;
            } else if (key == "agree") {
                double a = 0;
                line >> a >> r.mapProhibited >> r.fclHits;
                r.agree = a;
            } else if (key == "done") {
                r.done = true;
            } else {
                double s = 0;
                line >> s;
                r.runs[key].push_back(s);
                if (key == "map") {
                    double peak = -1;
                    line >> peak;
                    r.peaks.push_back(peak);
                }
            }
        }
    }
    ::close(fd[0]);
    int status = 0;
    ::waitpid(pid, &status, 0);
    if (r.stalled.empty() && !r.done && r.error.empty())
        r.error = WIFSIGNALED(status) ? "the child died of signal " +
                                            std::to_string(WTERMSIG(status)) + " in " + stage
                                      : "the child stopped in " + stage;
    return r;
}

std::vector<fs::path> problems(const Options& o) {
    std::vector<fs::path> out;
    for (const fs::path& dir : {o.data, o.data / "2D", o.data / "3D"}) {
        std::error_code ec;
        for (const auto& e : fs::directory_iterator(dir, ec))
            if (e.path().extension() == ".cfg") out.push_back(e.path());
    }
    // The order (2-D first), then any other problem by name.
    auto rank = [](const fs::path& p) {
        const std::string order[] = {"Maze_planar", "BugTrap_planar", "cubicles", "Easy",
                                     "alpha-1.5"};
        return std::find(std::begin(order), std::end(order), p.stem().string()) - std::begin(order);
    };
    std::sort(out.begin(), out.end(), [&](const fs::path& a, const fs::path& b) {
        return std::pair(rank(a), a.filename()) < std::pair(rank(b), b.filename());
    });
    return out;
}

std::string cell(const std::vector<double>& v, const char* fmt, double scale = 1) {
    if (v.empty()) return "-";
    char b[32];
    std::snprintf(b, sizeof b, fmt, median(v) * scale);
    return b;
}

} // namespace

int main(int argc, char** argv) {
    Options o;
    const char* env = std::getenv("ORIENTEER_OMPLAPP_DIR");
    o.data = env && *env ? fs::path(env) : fs::path(ORIENTEER_SOURCE_DIR) / "tests/data/omplapp";
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) {
                std::fprintf(stderr, "%s needs a value\n", a.c_str());
                std::exit(2);
            }
            return argv[++i];
        };
        if (a == "--reps")
            o.reps = std::max(1, std::atoi(value().c_str()));
        else if (a.rfind("--benchmark_repetitions=", 0) == 0)
            o.reps = std::max(1, std::atoi(a.c_str() + std::strlen("--benchmark_repetitions=")));
        else if (a.rfind("--benchmark_", 0) == 0)
            continue;
        else if (a == "--max-seconds")
            o.maxSeconds = std::atof(value().c_str());
        else if (a == "--max-mb")
            o.maxMb = std::atof(value().c_str());
        else if (a == "--n")
            o.n = std::max<std::size_t>(1, static_cast<std::size_t>(std::atof(value().c_str())));
        else if (a == "--problem")
            o.only = value();
        else if (a == "--help" || a == "-h") {
            std::printf("mapmakers_mesh_bench [DATA_DIR] [--reps N] [--max-seconds S] "
                        "[--max-mb M] [--n N] [--problem NAME]\n");
            return 0;
        } else if (!a.empty() && a[0] != '-')
            o.data = a;
        else {
            std::fprintf(stderr, "unknown option %s\n", a.c_str());
            return 2;
        }
    }
    char tmpl[] = "/tmp/mapmakers_mesh_bench.XXXXXX";
    if (!::mkdtemp(tmpl)) return 1;
    const fs::path tmp = tmpl;

    std::printf("OMPL.app data: %s; medians of %d runs; %zu random configurations; budget %.0f s "
                "a run, %.0f MB; counting allocator %s\n",
                o.data.c_str(), o.reps, o.n, o.maxSeconds, o.maxMb,
                memory::counting() ? "linked" : "ABSENT (peak unavailable)");
    const std::vector<fs::path> found = problems(o);
    for (const char* want : {"Maze_planar", "BugTrap_planar", "cubicles", "Easy", "alpha-1.5"}) {
        if (!o.only.empty() && std::string(want).find(o.only) == std::string::npos) continue;
        if (std::none_of(found.begin(), found.end(),
                         [&](const fs::path& p) { return p.stem() == want; }))
            std::printf("%-16s skipped: %s.cfg not in %s (or its 2D/, 3D/)\n", want, want,
                        o.data.c_str());
    }
    std::printf("%-16s %4s | %8s %9s %9s %11s %10s %8s %7s %6s %6s %7s %6s | %s\n", "problem",
                "DOFs", "import s", "map s", "peak MB", "classify s", "FCL s", "speed-up",
                "agree %", "map P%", "FCL P%", "flats", "pairs", "targets (issue #13)");
    for (const fs::path& cfg : found) {
        const std::string name = cfg.stem().string();
        if (!o.only.empty() && name.find(o.only) == std::string::npos) continue;
        const Result r = run(o, cfg, tmp);
        if (!r.error.empty() && r.runs.empty()) {
            std::printf("%-16s skipped: %s\n", name.c_str(), r.error.c_str());
            continue;
        }
        auto get = [&](const char* k) {
            const auto it = r.runs.find(k);
            return it == r.runs.end() ? std::vector<double>{} : it->second;
        };
        std::vector<double> peaks;
        for (double p : r.peaks)
            if (p >= 0) peaks.push_back(p);
        const auto imp = get("import"), map = get("map"), cls = get("classify"), fc = get("fcl");
        std::string mapS = cell(map, "%.4f"), classS = cell(cls, "%.4f");
        std::string peakS = cell(peaks, "%.1f", 1.0 / 1048576);
        if (map.empty() && !r.stalled.empty()) {
            mapS = "over budget";
            if (r.heapSoFar > 0) peakS = ">=" + cell({r.heapSoFar / 1048576}, "%.0f");
        }
        if (cls.empty() && !map.empty() && !r.stalled.empty()) classS = "over budget";
        if (r.classifyEstimate) classS = "~" + cell({*r.classifyEstimate}, "%.1f") + " est";
        const std::optional<double> classifySeconds =
            !cls.empty() ? std::optional<double>(median(cls)) : r.classifyEstimate;
        const std::string speed =
            !classifySeconds || fc.empty() ? "-" : cell({median(fc) / *classifySeconds}, "%.2fx");
        // Targets: 2-D imports and maps in < 50 ms; batch ≥ 5x the mesh FCL check; alpha mapped
        // precisely in < 60 s and < 4 GB.
        std::string targets;
        auto mark = [](bool ok) { return ok ? "met" : "MISSED"; };
        if (r.dofs == 3) {
            if (!imp.empty() && !map.empty())
                targets += std::string("import+map<50ms ") +
                           mark(median(imp) + median(map) < 0.05) + " (" +
                           cell({(median(imp) + median(map)) * 1e3}, "%.0f") + " ms); ";
            else
                targets += "import+map<50ms MISSED (no map); ";
        }
        if (classifySeconds && !fc.empty())
            targets += std::string(">=5x ") + mark(median(fc) / *classifySeconds >= 5);
        else
            targets += ">=5x MISSED (no map)";
        // docs/scene-format.md "Meshes": a hull stood in for an open component, so the map is
        // conservative, not precise.
        const bool conservative =
            std::any_of(r.notes.begin(), r.notes.end(), [](const std::string& n) {
                return n.find("conservative: hulls") != std::string::npos;
            });
        if (conservative) targets += "; map CONSERVATIVE (hulls of open components)";
        if (name.rfind("alpha", 0) == 0) {
            const bool ok = !map.empty() && !conservative && median(map) < 60 &&
                            (peaks.empty() || median(peaks) < 4096.0 * 1048576);
            targets += std::string("; precise,<60s,<4GB ") + mark(ok);
        }
        if (!r.stalled.empty())
            targets += "; over budget in " + r.stalled + " (--max-seconds " +
                       cell({o.maxSeconds}, "%.0f") + ", --max-mb " + cell({o.maxMb}, "%.0f") + ")";
        if (!r.endsFree.empty() && r.endsFree != "11")
            targets += "; FCL finds start/goal in collision (" + r.endsFree + ")";
        if (!r.error.empty()) targets += "; error: " + r.error;
        const std::string flats = r.flats ? std::to_string(r.flats) : "-";
        const std::string pairs = r.pairs ? std::to_string(r.pairs) : "-";
        std::printf("%-16s %4d | %8s %9s %9s %11s %10s %8s %7s %6s %6s %7s %6s | %s\n",
                    name.c_str(), r.dofs, cell(imp, "%.4f").c_str(), mapS.c_str(), peakS.c_str(),
                    classS.c_str(), cell(fc, "%.4f").c_str(), speed.c_str(),
                    r.agree ? cell({*r.agree}, "%.2f").c_str() : "-",
                    r.agree ? cell({r.mapProhibited}, "%.1f").c_str() : "-",
                    r.agree ? cell({r.fclHits}, "%.1f").c_str() : "-", flats.c_str(), pairs.c_str(),
                    targets.c_str());
        // What the map was made of (the import's decisions; the repairs are on stderr): for
        // a map over budget or conservative, that is what blocks the target.
        if (map.empty() || conservative)
            for (const auto& n : r.notes)
                if (n.find(": solid:") != std::string::npos ||
                    n.find(": component ") != std::string::npos)
                    std::printf("    %s\n",
                                n.substr(n.rfind("cspace import: ", 0) == 0 ? 15 : 0).c_str());
        std::fflush(stdout);
    }
    std::error_code ec;
    fs::remove_all(tmp, ec);
    return 0;
}
