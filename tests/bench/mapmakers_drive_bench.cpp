// Issue #15: `cspace drive` (motion/drive.hpp, thesis §9.6.1) on precise maps: the time per
// contact event (target: under 1 ms). Two paths, each run --reps times (default 5), medians:
//   indexing cycle — resources/scenes/indexing_cycles_2d.json, one cycle of the bar (in, up,
//     out, down; 4 drives), the wheel free: one contact followed along a curved surface, in
//     long stretches where it is proven alone, else chord by chord (a chord meeting it again
//     is an event, `continuing`);
//   6-DOF bounce — resources/scenes/housing_catch_3d_6dof.json, the catch (x y z phi theta psi)
//     100 times across (y to ±3.5, outside), into the housing's outer face (x, y free) and back
//     out: 300 drives, 100 new contacts, each a jam (the face's normal has no y).
//
//   mapmakers_drive_bench [--reps N] [--path indexing|bounce]   (--benchmark_* flags ignored)
//
// A contact event is a DriveEvent: a stretch of the drive ends where the motion meets a
// constraint that was not active (drive.hpp). It is either a new contact (two bodies begin to
// touch, `continuing` false) or a chord event (a stretch across a curved contact meeting that
// same contact again, `continuing` true); every event costs one stretch traced to the map's
// exact first hit and the contact analysis and least-change solve at its end. The time of a
// path is that of all its drives (map built beforehand, not timed), so ms/event divides in the
// free stretches too.
//
// Columns: drives; events (all DriveEvents) and new (those not continuing); stretches traced;
// ms (wall) and cpu ms (this process's CPU time: on a loaded machine the steadier figure) for
// the whole path; ms/event = ms / events; ms/new = ms / new contacts; ms/str = ms / stretches
// (following a curved contact is stretches, not events: the indexing cycle meets 2 contacts).
#include "bench/bench_timing.hpp"
#include "orienteer/mapmakers/motion/drive.hpp"
#include "orienteer/mapmakers/precise/precise_map.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <functional>
#include <string>
#include <vector>

using namespace orienteer::mapmakers;
using orienteer::bench::median;
using orienteer::bench::now;

namespace {

struct Leg {
    std::vector<DriveRole> roles;
    std::vector<double> target;
};

struct Tally {
    std::size_t drives = 0, events = 0, contacts = 0, steps = 0;
};

Tally runPath(const PreciseMap& map, std::vector<double> q, const std::vector<Leg>& legs) {
    Tally t;
    for (const Leg& leg : legs) {
        const DriveResult r = drive(map, {q, leg.roles, leg.target});
        ++t.drives;
        t.events += r.events.size();
        for (const DriveEvent& e : r.events)
            t.contacts += e.continuing ? 0 : 1;
        t.steps += r.steps;
        q = r.end;
    }
    return t;
}

double cpuNow() {
    return double(std::clock()) / CLOCKS_PER_SEC;
}

void row(const char* name, const PreciseMap& map, const std::vector<double>& from,
         const std::vector<Leg>& legs, int reps) {
    std::vector<double> ms, cpu;
    Tally tally;
    for (int i = 0; i < reps; ++i) {
        const double t0 = now(), c0 = cpuNow();
        tally = runPath(map, from, legs);
        ms.push_back(1e3 * (now() - t0));
        cpu.push_back(1e3 * (cpuNow() - c0));
    }
    const double m = median(ms);
    std::printf("%-16s %6zu %7zu %5zu %9zu %9.1f %9.1f %9.3f %9.3f %9.3f\n", name, tally.drives,
                tally.events, tally.contacts, tally.steps, m, median(cpu),
                tally.events ? m / double(tally.events) : 0.0,
                tally.contacts ? m / double(tally.contacts) : 0.0,
                tally.steps ? m / double(tally.steps) : 0.0);
}

Scene scene(const char* file) {
    return loadScene(std::string(ORIENTEER_SOURCE_DIR) + "/resources/scenes/" + file);
}

} // namespace

int main(int argc, char** argv) {
    int reps = 5;
    std::string only;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--reps") == 0 && i + 1 < argc) {
            reps = std::max(1, std::atoi(argv[++i]));
        } else if (std::strcmp(argv[i], "--path") == 0 && i + 1 < argc &&
                   (std::strcmp(argv[i + 1], "indexing") == 0 ||
                    std::strcmp(argv[i + 1], "bounce") == 0)) {
            only = argv[++i];
        } else if (std::strncmp(argv[i], "--benchmark", 11) != 0) {
            std::fprintf(stderr,
                         "usage: mapmakers_drive_bench [--reps N] [--path indexing|bounce]\n");
            return 2;
        }
    }
    std::printf("%-16s %6s %7s %5s %9s %9s %9s %9s %9s %9s\n", "path", "drives", "events", "new",
                "stretches", "ms", "cpu ms", "ms/event", "ms/new", "ms/str");
    constexpr auto D = DriveRole::Driven, F = DriveRole::Free, X = DriveRole::Fixed;
    if (only.empty() || only == "indexing") {
        const Scene s = scene("indexing_cycles_2d.json");
        const PreciseMap map = PreciseMap::build(s);
        const double rest =
            std::atan2(std::sqrt(5.09), 2) + std::atan2(0.3, 3) - std::acos(-1.0) / 2;
        const std::vector<Leg> cycle = {{{F, X, D}, {0, 0, 4}},
                                        {{F, D, X}, {0, 1.5, 0}},
                                        {{F, X, D}, {0, 0, -3}},
                                        {{F, D, X}, {0, 0, 0}}};
        row("indexing cycle", map, {rest, 0, -3}, cycle, reps);
    }
    if (only.empty() || only == "bounce") {
        const Scene s = scene("housing_catch_3d_6dof.json");
        const PreciseMap map = PreciseMap::build(s);
        std::vector<Leg> legs;
        for (int i = 0; i < 100; ++i) {
            const double y = i % 2 ? -3.5 : 3.5;
            legs.push_back({{X, D, X, X, X, X}, {0, y, 0, 0, 0, 0}});  // across, outside
            legs.push_back({{D, F, X, X, X, X}, {-1, 0, 0, 0, 0, 0}}); // in: meets the face
            legs.push_back({{D, X, X, X, X, X}, {-6, 0, 0, 0, 0, 0}}); // back out
        }
        row("6-DOF bounce", map, {-6, 0, 0, 0, 0, 0}, legs, reps);
    }
    return 0;
}
